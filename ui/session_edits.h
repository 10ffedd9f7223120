// The workbench's edits of a session that wait for the running job to end (the session is the
// worker's until then): pose flags, regions of interest, parameters. Each entry carries what it
// takes again once applied; an edit of something already queued replaces the queued one and
// keeps the stronger of the two effects (a detection parameter changed, then a solver one: the
// poses are still detected again).
#pragma once

#include <any>
#include <functional>
#include <string>
#include <vector>

#include "pipeline/session.h"

namespace ringcal::ui {

// What an edit takes again: nothing, the solve (from the cached detections), or the detection
// (and then the solve, once the user has calibrated).
enum class EditEffect { kNone = 0, kSolve = 1, kDetect = 2 };

class SessionEdits {
 public:
  // Applies the edit to the session; `effect` is the entry's, which an edit replaced may have
  // made stronger than the one it was queued with.
  using Apply = std::function<void(pipeline::Session* session, EditEffect effect)>;

  // Queues an edit of `key` ("use/p01", "image_roi/p01", "options"); `value` is what it sets,
  // for Queued().
  void Push(const std::string& key, EditEffect effect, Apply apply, std::any value = {});
  // The value last queued for `key`, or null.
  template <typename T>
  const T* Queued(const std::string& key) const {
    for (const Entry& e : entries_)
      if (e.key == key) return std::any_cast<T>(&e.value);
    return nullptr;
  }
  bool empty() const { return entries_.empty(); }
  // Applies every queued edit in the order queued, empties the queue and returns the strongest
  // effect among them.
  EditEffect ApplyAll(pipeline::Session* session);
  void Clear() { entries_.clear(); }

 private:
  struct Entry {
    std::string key;
    EditEffect effect = EditEffect::kNone;
    Apply apply;
    std::any value;
  };
  std::vector<Entry> entries_;
};

}  // namespace ringcal::ui
