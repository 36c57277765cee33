#pragma once
// Polling file watcher for hot reload: remembers (exists, mtime, size) per file and reports
// which changed since the last poll. Polling (a few stat() calls every quarter second) is
// portable and cheap for the handful of files a pipeline depends on.
#include <filesystem>
#include <vector>

namespace facet::app {

class FileWatcher {
public:
    // Replaces the watched set and records the files' current state (no change reported).
    void watch(std::vector<std::filesystem::path> files);
    // Files whose state differs from the last poll (or watch()); updates the recorded state.
    std::vector<std::filesystem::path> poll();
    const std::vector<std::filesystem::path>& files() const { return files_; }

private:
    struct Stamp {
        bool exists = false;
        std::filesystem::file_time_type mtime{};
        std::uintmax_t size = 0;
        bool operator==(const Stamp&) const = default;
    };
    static Stamp stamp(const std::filesystem::path& p);
    std::vector<std::filesystem::path> files_;
    std::vector<Stamp> stamps_;
};

}  // namespace facet::app
