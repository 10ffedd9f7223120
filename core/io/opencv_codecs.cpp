#include "io/opencv_codecs.h"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <system_error>
#include <vector>

namespace ringcal {

namespace {

namespace fs = std::filesystem;

using DecodeFn = int (*)(const unsigned char*, size_t, int, cv::Mat*, char*, size_t);
using EncodeFn = int (*)(const char*, const cv::Mat*, std::string*, char*, size_t);

struct Plugin {
  DecodeFn decode = nullptr;
  EncodeFn encode = nullptr;
  std::string why;  // why it could not be loaded
};

// Where the plugin is: installed beside the executable's tree (a .deb puts ringcal in /usr/bin
// and the plugin in /usr/lib/ringcal), or, for a program of this build tree, where the build made
// it (an installed ringcal never falls back on a build folder that happens to be there).
std::vector<fs::path> PluginPlaces() {
  std::error_code ec;
  const std::string exe = fs::read_symlink("/proc/self/exe", ec).string();
  if (ec) return {};
#if defined(RINGCAL_OPENCV_CODECS_BUILT_AT) && defined(RINGCAL_BUILD_TREE)
  const std::string tree = std::string(RINGCAL_BUILD_TREE) + "/";
  if (exe.compare(0, tree.size(), tree) == 0) return {fs::path(RINGCAL_OPENCV_CODECS_BUILT_AT)};
#endif
  return {fs::path(exe).parent_path() / kOpenCvCodecsInstallDir / kOpenCvCodecsPlugin};
}

const Plugin& LoadedPlugin() {
  static Plugin plugin;
  static std::once_flag once;
  std::call_once(once, [] {
    std::string tried;
    for (const fs::path& place : PluginPlaces()) {
      std::error_code ec;
      if (!fs::exists(place, ec)) {
        tried += (tried.empty() ? "" : ", ") + place.string();
        continue;
      }
      void* handle = dlopen(place.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle) {
        plugin.why = std::string("OpenCV's image codecs could not be loaded: ") + dlerror();
        return;
      }
      plugin.decode = reinterpret_cast<DecodeFn>(dlsym(handle, "ringcal_opencv_decode"));
      plugin.encode = reinterpret_cast<EncodeFn>(dlsym(handle, "ringcal_opencv_encode"));
      if (!plugin.decode || !plugin.encode)
        plugin.why = place.string() + " is not ringcal's OpenCV codec plugin";
      return;  // the handle stays open for the life of the process
    }
    plugin.why =
        std::string("this format needs ringcal's OpenCV codec plugin, not found (") + tried + ")";
  });
  return plugin;
}

constexpr size_t kWhySize = 400;

// What the plugin's entry points return (opencv_codecs_plugin.cpp): 1 done, 2 refused as too
// large, anything else (0) not done.
constexpr int kPluginDone = 1;
constexpr int kPluginTooLarge = 2;

// The kind of a missing or foreign plugin: this ringcal, as installed, cannot read or write the
// format.
constexpr StatusCode kNoPlugin = StatusCode::kUnsupported;

}  // namespace

StatusOr<cv::Mat> OpenCvDecode(const std::string& bytes, bool gray) {
  const Plugin& p = LoadedPlugin();
  if (!p.decode) return Status::Error(kNoPlugin, p.why);
  cv::Mat image;
  char why[kWhySize] = {0};
  const int done = p.decode(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(),
                            gray ? 1 : 0, &image, why, sizeof why);
  if (done != kPluginDone)
    return Status::Error(done == kPluginTooLarge ? StatusCode::kTooLarge : StatusCode::kMalformed,
                         why);
  return image;
}

StatusOr<std::string> OpenCvEncode(const std::string& extension, const cv::Mat& image) {
  const Plugin& p = LoadedPlugin();
  if (!p.encode) return Status::Error(kNoPlugin, p.why);
  std::string bytes;
  char why[kWhySize] = {0};
  if (p.encode(extension.c_str(), &image, &bytes, why, sizeof why) != kPluginDone)
    return Status::Error(StatusCode::kWriteFailed, why);
  return bytes;
}

}  // namespace ringcal
