// The workbench's edits of a session that wait for the running job to end (the session is the
// worker's until then): pose flags, regions of interest, parameters. An edit of something already
// queued replaces the queued one; each says, once applied, what it takes again, so that edits
// undone before they were applied take nothing.
#pragma once

#include <any>
#include <functional>
#include <string>
#include <vector>

#include "pipeline/session.h"

namespace ringcal::ui {

// What an applied edit takes again: nothing (it changed nothing), the solve (from the cached
// detections), or the detection (and then the solve, once the user has calibrated).
enum class EditEffect { kNone = 0, kSolve = 1, kDetect = 2 };

// The queue's keys: what an edit sets.
std::string UseKey(const std::string& pose);
std::string ImageRoiKey(const std::string& pose);
std::string LidarRoiKey(const std::string& pose);
inline constexpr const char* kOptionsKey = "options";

class SessionEdits {
 public:
  // Applies the edit to the session and says what it takes again.
  using Apply = std::function<EditEffect(pipeline::Session* session)>;

  // Queues an edit of `key`; `value` is what it sets, for Queued().
  void Push(const std::string& key, Apply apply, std::any value = {});
  // The value last queued for `key`, or null.
  template <typename T>
  const T* Queued(const std::string& key) const {
    for (const Entry& e : entries_)
      if (e.key == key) return std::any_cast<T>(&e.value);
    return nullptr;
  }
  bool empty() const { return entries_.empty(); }
  size_t size() const { return entries_.size(); }
  // Applies every queued edit in the order queued, empties the queue and returns the strongest
  // effect among them.
  EditEffect ApplyAll(pipeline::Session* session);
  void Clear() { entries_.clear(); }

 private:
  struct Entry {
    std::string key;
    Apply apply;
    std::any value;
  };
  std::vector<Entry> entries_;
};

}  // namespace ringcal::ui
