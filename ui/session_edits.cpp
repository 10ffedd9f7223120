#include "session_edits.h"

#include <algorithm>

namespace ringcal::ui {

std::string UseKey(const std::string& pose) {
  return "use/" + pose;
}

std::string ImageRoiKey(const std::string& pose) {
  return "image_roi/" + pose;
}

std::string LidarRoiKey(const std::string& pose) {
  return "lidar_roi/" + pose;
}

void SessionEdits::Push(const std::string& key, Apply apply, std::any value) {
  for (Entry& e : entries_)
    if (e.key == key) {
      e.apply = std::move(apply);
      e.value = std::move(value);
      return;
    }
  entries_.push_back({key, std::move(apply), std::move(value)});
}

EditEffect SessionEdits::ApplyAll(pipeline::Session* session) {
  EditEffect strongest = EditEffect::kNone;
  std::vector<Entry> entries;
  entries.swap(entries_);
  for (Entry& e : entries) strongest = std::max(strongest, e.apply(session));
  return strongest;
}

}  // namespace ringcal::ui
