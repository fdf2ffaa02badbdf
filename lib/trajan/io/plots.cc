#include "trajan/io/plots.h"

#include "trajan/io/child_process.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace trajan::io {
namespace {

namespace fs = std::filesystem;

struct Quantity {
  const char* name;    // file and title
  const char* prefix;  // CSV column prefix
  const char* unit;
};

constexpr Quantity kQuantities[] = {{"position", "q", "rad"},
                                    {"velocity", "qd", "rad/s"},
                                    {"acceleration", "qdd", "rad/s^2"},
                                    {"jerk", "qddd", "rad/s^3"}};

// gnuplot's single-quoted string (a quote doubled).
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

struct Panel {
  std::string column, unit;
};

std::vector<Panel> joint_panels(const std::string& prefix, const std::string& unit, int joints) {
  std::vector<Panel> panels;
  for (int i = 1; i <= joints; ++i) panels.push_back({prefix + std::to_string(i), unit});
  return panels;
}

// One figure: a panel per column, each file's column against t, with +-limit lines (per panel) when finite.
void figure(std::ostream& gp, const std::string& output, const std::string& title, const std::vector<std::string>& files,
            const std::vector<std::string>& labels, const std::vector<Panel>& panels, const Eigen::VectorXd* limit,
            int stride) {
  const int count = static_cast<int>(panels.size());
  gp << "set output " << quoted(output) << "\n";
  gp << "set multiplot layout " << count << ",1 title " << quoted(title) << "\n";
  for (int i = 1; i <= count; ++i) {
    const std::string& column = panels[i - 1].column;
    gp << "set ylabel " << quoted(column + " [" + panels[i - 1].unit + "]") << " noenhanced\n";
    gp << (i == count ? "set xlabel 't [s]'\n" : "unset xlabel\n");
    gp << "plot ";
    for (std::size_t f = 0; f < files.size(); ++f) {
      gp << (f ? ", " : "") << quoted(files[f]) << " every " << stride << " using (column('t')):(column(" << quoted(column)
         << ")) with lines lw 1.5 title " << quoted(labels[f]);
    }
    if (limit != nullptr && std::isfinite((*limit)[i - 1])) {
      const double l = (*limit)[i - 1];
      gp << ", " << l << " with lines dt 2 lc rgb 'black' title 'limit', " << -l
         << " with lines dt 2 lc rgb 'black' notitle";
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
}

}  // namespace

PlotOutcome render_plots(const PlotInput& input) {
  const fs::path dir = input.directory;
  const int joints = input.limits.num_joints();
  std::vector<std::string> trajectory_files, log_files;
  for (const std::string& p : input.profiles) trajectory_files.push_back((dir / (p + ".csv")).string());
  for (const std::string& p : input.simulated) log_files.push_back((dir / (p + "-log.csv")).string());

  std::vector<std::string> names;  // final file names, in order
  std::ostringstream gp;
  gp << "set datafile separator ','\nset datafile columnheaders\nset grid\nset key outside right\n";
  for (const char* terminal : {"svg", "png"}) {
    const bool svg = std::string(terminal) == "svg";
    gp << (svg ? "set terminal svg size 1000," : "set terminal pngcairo size 1000,") << 220 * joints + 60
       << (svg ? " dynamic font 'sans,10'\n" : " font 'sans,9'\n");
    const Eigen::VectorXd* limits[] = {nullptr, &input.limits.velocity, &input.limits.acceleration, &input.limits.jerk};
    for (int q = 0; q < 4; ++q) {
      const std::string name = std::string(kQuantities[q].name) + "." + terminal;
      figure(gp, (dir / ("." + name + ".tmp")).string(), kQuantities[q].name, trajectory_files, input.profiles,
             joint_panels(kQuantities[q].prefix, kQuantities[q].unit, joints), limits[q], std::max(1, input.stride));
      names.push_back(name);
    }
    if (!log_files.empty()) {
      const std::string name = std::string("tracking_error.") + terminal;
      figure(gp, (dir / ("." + name + ".tmp")).string(), "tracking error q_desired - q", log_files, input.simulated,
             joint_panels("e", "rad", joints), nullptr, std::max(1, input.stride));
      names.push_back(name);
    }
    if (!log_files.empty() && input.contact) {
      const std::string name = std::string("contact.") + terminal;
      figure(gp, (dir / ("." + name + ".tmp")).string(),
             "normal force error n . (F_d - F), tool error along the surface, distance from it", log_files,
             input.simulated, {{"force_error", "N"}, {"free_error", "m"}, {"distance", "m"}}, nullptr,
             std::max(1, input.stride));
      names.push_back(name);
    }
  }
  const fs::path script = dir / ".plots.gp", log = dir / ".plots.log";
  {
    std::ofstream out(script);
    out << gp.str();
  }
  const int status = run_process({"gnuplot", script.string()}, log);
  std::string messages;
  {
    std::ifstream in(log);
    std::ostringstream text;
    text << in.rdbuf();
    messages = text.str();
  }
  std::error_code ignored;
  fs::remove(script, ignored);
  fs::remove(log, ignored);
  PlotOutcome outcome;
  if (status != 0) {
    for (const std::string& name : names) fs::remove(dir / ("." + name + ".tmp"), ignored);
    outcome.problem = status < 0 ? "gnuplot was not found (Debian: apt-get install gnuplot-nox)"
                                 : "gnuplot failed: " + messages.substr(0, messages.find('\n', 200));
    return outcome;
  }
  for (const std::string& name : names) {
    fs::rename(dir / ("." + name + ".tmp"), dir / name);
    outcome.files.push_back(name);
  }
  return outcome;
}

}  // namespace trajan::io
