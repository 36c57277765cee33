#include "app/file_watch.h"

#include <algorithm>

namespace facet::app {

FileWatcher::Stamp FileWatcher::stamp(const std::filesystem::path& p) {
    std::error_code ec;
    Stamp s;
    if (!std::filesystem::is_regular_file(p, ec)) return s;
    s.exists = true;
    s.mtime = std::filesystem::last_write_time(p, ec);
    s.size = std::filesystem::file_size(p, ec);
    return s;
}

void FileWatcher::watch(std::vector<std::filesystem::path> files) {
    std::sort(files.begin(), files.end());
    files.erase(std::unique(files.begin(), files.end()), files.end());
    files_ = std::move(files);
    stamps_.clear();
    for (const auto& f : files_)
        stamps_.push_back(stamp(f));
}

std::vector<std::filesystem::path> FileWatcher::poll() {
    std::vector<std::filesystem::path> changed;
    for (std::size_t i = 0; i < files_.size(); ++i) {
        Stamp now = stamp(files_[i]);
        if (!(now == stamps_[i])) {
            stamps_[i] = now;
            changed.push_back(files_[i]);
        }
    }
    return changed;
}

}  // namespace facet::app
