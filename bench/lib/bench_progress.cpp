#include "bench/lib/bench_progress.h"

#include <cmath>
#include <cstdio>

namespace facet::app::bench {

std::string Progress::format_duration(double s) {
    if (!(s >= 0.0)) s = 0.0;
    const long t = std::lround(s);
    char buf[32];
    if (t < 60)
        std::snprintf(buf, sizeof buf, "%lds", t);
    else if (t < 3600)
        std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
    else
        std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t % 3600) / 60);
    return buf;
}

void Progress::begin(const std::string& phase, int total) {
    phase_ = phase;
    total_ = total;
    finished_ = 0;
    start_ = std::chrono::steady_clock::now();
    if (!tty_) out_ << phase_ << ": " << total_ << " points\n" << std::flush;
}

std::string Progress::eta() const {
    if (finished_ == 0) return "ETA --";
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    return "ETA " + format_duration(elapsed / finished_ * (total_ - finished_));
}

void Progress::step(const std::string& what) {
    what_ = what;
    if (!tty_) return;
    out_ << "\r\033[K" << phase_ << " [" << finished_ + 1 << "/" << total_ << "] " << what_ << "  "
         << eta() << std::flush;
}

void Progress::done(const std::string& result) {
    ++finished_;
    if (tty_) {
        out_ << "\r\033[K" << phase_ << " [" << finished_ << "/" << total_ << "] " << what_ << ": "
             << result << "  " << eta() << std::flush;
    } else {
        out_ << phase_ << " [" << finished_ << "/" << total_ << "] " << what_ << ": " << result;
        if (finished_ < total_) out_ << "  (" << eta() << ")";
        out_ << "\n" << std::flush;
    }
}

void Progress::end() {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (tty_) out_ << "\r\033[K";
    out_ << phase_ << ": " << finished_ << " points in " << format_duration(elapsed) << "\n"
         << std::flush;
}

}  // namespace facet::app::bench
