// progress_line.h — "frame 12/60, 3.1 s left" on standard error for renders that take a while
// (animations, contact sheets).
//
// On a terminal the line is redrawn in place (carriage return) at most ten times a second and ended
// with a newline when the last step is done; into a file or pipe it prints a line at each tenth of the
// total, so a CI log shows progress without thousands of lines. The time left is the mean time per
// step so far times the steps left. Nothing is printed for a total of one step.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace shadelab::app {

class ProgressLine {
public:
    // `unit` names one step ("frame", "cell").
    ProgressLine(std::string unit, int total, std::FILE* out = stderr);
    void step();  // one more step done

private:
    std::string unit_;
    int total_;
    int done_ = 0;
    int last_tenth_ = 0;
    std::FILE* out_;
    bool terminal_;
    std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace shadelab::app
