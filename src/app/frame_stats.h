#pragma once
// What the viewer reports about its own cost: the frame times of a run (--report-frame-times)
// and the CPU time the process has used (--measure-idle), kept out of the run loop.
#include <string>
#include <vector>

namespace skin::app {

// The CPU time the whole process has used (every thread, Mesa's included), from
// /proc/self/stat; negative where there is none.
double processCpuSeconds();

// "viewer: N frames, mean ..., median ..., 95th percentile ..., longest ..." over the frame
// times in seconds, the first 5 left out (start-up: shader compiles, uploads); then the same
// frames without their drawing (`withoutDrawing`, when given: the UI thread's own work, which
// blocks input whatever the GPU); empty when there are too few frames to say anything.
std::string frameTimeSummary(const std::vector<double>& seconds, const std::vector<double>& withoutDrawing = {});

}  // namespace skin::app
