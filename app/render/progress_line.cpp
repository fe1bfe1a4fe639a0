// progress_line.cpp — see progress_line.h.
#include "progress_line.h"

#include <unistd.h>

#include <utility>

namespace shadelab::app {

ProgressLine::ProgressLine(std::string unit, int total, std::FILE* out)
    : unit_(std::move(unit)),
      total_(total),
      out_(out),
      terminal_(::isatty(::fileno(out)) == 1),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void ProgressLine::step() {
    ++done_;
    if (total_ <= 1) return;
    const auto now = std::chrono::steady_clock::now();
    const int tenth = done_ * 10 / total_;
    const bool last = done_ >= total_;
    if (terminal_ ? !last && now - last_draw_ < std::chrono::milliseconds(100) : tenth == last_tenth_ && !last) return;
    last_draw_ = now;
    last_tenth_ = tenth;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double left = elapsed / done_ * (total_ - done_);
    std::fprintf(out_, "%s%s %d/%d, %.1f s %s%s", terminal_ ? "\r" : "", unit_.c_str(), done_, total_,
                 last ? elapsed : left, last ? "in all" : "left", terminal_ && !last ? "   " : "\n");
    std::fflush(out_);
}

}  // namespace shadelab::app
