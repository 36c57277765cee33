#pragma once
// Progress of the long benchmark work: on a terminal one line rewritten in place with the
// current point, the count and an ETA from the mean time per unit so far; otherwise (a log, CI)
// one plain line per finished point.
#include <chrono>
#include <ostream>
#include <string>

namespace facet::app::bench {

class Progress {
public:
    Progress(std::ostream& out, bool tty) : out_(out), tty_(tty) {}
    // Starts a phase of `total` units (points, frames...).
    void begin(const std::string& phase, int total);
    // Before each unit: shows what is being done (terminal only).
    void step(const std::string& what);
    // After each unit: `result` is appended ("12.3 ms, RMSE 0.012").
    void done(const std::string& result);
    void end();
    static std::string format_duration(double seconds);  // "42s", "3m07s", "1h02m"

private:
    std::ostream& out_;
    bool tty_;
    std::string phase_, what_;
    int total_ = 0, finished_ = 0;
    std::chrono::steady_clock::time_point start_;
    std::string eta() const;
};

}  // namespace facet::app::bench
