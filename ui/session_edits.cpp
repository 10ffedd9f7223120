#include "session_edits.h"

#include <algorithm>

namespace ringcal::ui {

void SessionEdits::Push(const std::string& key, EditEffect effect, Apply apply, std::any value) {
  for (Entry& e : entries_)
    if (e.key == key) {
      e.effect = std::max(e.effect, effect);
      e.apply = std::move(apply);
      e.value = std::move(value);
      return;
    }
  entries_.push_back({key, effect, std::move(apply), std::move(value)});
}

EditEffect SessionEdits::ApplyAll(pipeline::Session* session) {
  EditEffect strongest = EditEffect::kNone;
  std::vector<Entry> entries;
  entries.swap(entries_);  // an edit applied may queue none, but the queue is empty for it
  for (Entry& e : entries) {
    e.apply(session, e.effect);
    strongest = std::max(strongest, e.effect);
  }
  return strongest;
}

}  // namespace ringcal::ui
