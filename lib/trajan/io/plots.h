#pragma once

// Plots of `trajan compare` (issue 6), rendered by gnuplot (Debian's gnuplot-nox) as SVG and PNG: position,
// velocity, acceleration and jerk, one panel per joint with every profile overlaid and the limits drawn, the
// tracking error of each simulated profile and, against an environment, its force and along-surface errors. gnuplot reads the trajectory and log CSVs the command has written.

#include <string>
#include <vector>

#include "trajan/core/joint_limits.h"

namespace trajan::io {

struct PlotInput {
  std::string directory;                 // where the CSVs are and the plots go
  std::vector<std::string> profiles;     // <profile>.csv in directory: trajectory CSVs
  std::vector<std::string> simulated;    // <profile>-log.csv in directory: simulation logs
  JointLimits limits;
  int stride = 1;  // plot every stride-th sample (plots need ~1,000 points per curve, not every sample)
  bool contact = false;  // the logs have an environment's columns: plot the force and along-surface errors
};

struct PlotOutcome {
  std::vector<std::string> files;  // written, names relative to directory (SVG first, then PNG, per quantity)
  std::string problem;             // empty on success; else why there are no plots (gnuplot missing or failing)
};

// Every plot or none: gnuplot writes temporaries that are renamed only when it succeeded.
PlotOutcome render_plots(const PlotInput& input);

}  // namespace trajan::io
