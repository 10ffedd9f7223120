// An undoable edit that sets a value (a parameter set, a pose's region): redo applies the value
// after the edit, undo the one before, both through the same function.
#pragma once

#include <QUndoCommand>
#include <functional>
#include <utility>

namespace ringcal::ui {

template <typename Value>
class ValueCommand : public QUndoCommand {
 public:
  ValueCommand(const QString& text, Value before, Value after,
               std::function<void(const Value&)> apply)
      : QUndoCommand(text),
        before_(std::move(before)),
        after_(std::move(after)),
        apply_(std::move(apply)) {}
  void redo() override { apply_(after_); }
  void undo() override { apply_(before_); }

 private:
  Value before_, after_;
  std::function<void(const Value&)> apply_;
};

}  // namespace ringcal::ui
