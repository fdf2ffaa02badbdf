#include "trajan/io/comparison_page.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace trajan::io {
namespace {

constexpr double kOverLimit = 1.0 + 1e-9;  // a ratio beyond rounding

std::string html_escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string percent(double ratio) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << 100.0 * ratio << " %";
  return s.str();
}

// A table cell of figures (right-aligned), marked when the ratio is over its limit; text_cell: words (left-aligned).
std::string cell(const std::string& text, double ratio = 0.0) {
  return std::string(ratio > kOverLimit ? "<td class=\"over\">" : "<td>") + html_escaped(text) + "</td>";
}
std::string text_cell(const std::string& text, int rows = 1) {
  const std::string span = rows > 1 ? " rowspan=\"" + std::to_string(rows) + "\"" : "";
  return "<td class=\"text\"" + span + ">" + html_escaped(text) + "</td>";
}

// A coordinate in the chart, to 0.1 px.
std::string px(double x) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << x;
  return s.str();
}

// A peak and its share of the limit: "114.9 (76.6 %)"; an infinite jerk is an impulse (the acceleration steps).
std::string peak_cell(double peak, double ratio, double limit) {
  if (std::isinf(peak)) return cell("impulse", ratio);
  if (std::isinf(limit)) return cell(rounded(peak) + " (no limit)");
  return cell(rounded(peak) + " (" + percent(ratio) + ")", ratio);
}

// The joint with the largest ratio, as "100.0 % (joint 3)" ("impulse" where the acceleration steps against a
// jerk limit); "no limit" when no joint has one.
std::string worst_cell(const Eigen::VectorXd& ratio, const Eigen::VectorXd& limit) {
  if (!limit.array().isFinite().any()) return cell("no limit");
  Eigen::Index joint = 0;
  const double worst = ratio.maxCoeff(&joint);
  const std::string which = " (joint " + std::to_string(joint + 1) + ")";
  return cell((std::isinf(worst) ? "impulse" : percent(worst)) + which, worst);
}

std::string duration_chart(const std::vector<ComparisonRow>& rows) {
  double longest = 0.0;
  for (const ComparisonRow& r : rows) {
    if (r.summary) longest = std::max(longest, r.summary->duration);
  }
  constexpr int kLabel = 150, kBar = 400, kRow = 24;
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kLabel + kBar + 90 << "\" height=\""
      << kRow * static_cast<int>(rows.size()) + 4 << "\" role=\"img\" aria-label=\"durations\">\n";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const ComparisonRow& r = rows[k];
    const int y = kRow * static_cast<int>(k);
    svg << "<text x=\"" << kLabel - 6 << "\" y=\"" << y + 16 << "\" text-anchor=\"end\">" << html_escaped(r.profile)
        << "</text>";
    // A bar to scale, red where the profile exceeds a limit, with its duration; a profile without figures, its status.
    if (!r.summary || longest <= 0.0) {
      svg << "<text x=\"" << kLabel << "\" y=\"" << y + 16 << "\" fill=\"#777\">" << html_escaped(r.status)
          << "</text>\n";
      continue;
    }
    const double width = kBar * r.summary->duration / longest;
    svg << "<rect x=\"" << kLabel << "\" y=\"" << y + 3 << "\" width=\"" << px(width) << "\" height=\"" << kRow - 6
        << "\" fill=\"" << (r.summary->max_violation > kOverLimit - 1.0 ? "#c33" : "#4a7ebb") << "\"/>"
        << "<text x=\"" << px(kLabel + width + 6) << "\" y=\"" << y + 16 << "\">" << rounded(r.summary->duration)
        << " s</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace

std::string rounded(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (std::isnan(x)) return "nan";
  std::ostringstream s;
  const double magnitude = std::abs(x);
  if (x == 0.0) {
    s << "0";
  } else if (magnitude >= 1e6 || magnitude < 1e-3) {
    s << std::scientific << std::setprecision(3) << x;
  } else {
    const int decimals = std::max(0, 3 - static_cast<int>(std::floor(std::log10(magnitude))));
    s << std::fixed << std::setprecision(decimals) << x;
  }
  return s.str();
}

std::string comparison_html(const std::string& title, const std::vector<ComparisonRow>& rows, const JointLimits& limits,
                            const std::string& units, bool with_torque, bool with_tracking,
                            const std::vector<std::string>& plots) {
  const double scale = units == "deg" ? 180.0 / M_PI : 1.0;  // the figures are SI (rad)
  const int n = limits.num_joints();
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << html_escaped(title)
    << "</title>\n<style>\nbody { font-family: sans-serif; margin: 1em; }\n"
       "table { border-collapse: collapse; font-size: 90%; margin-bottom: 1em; }\n"
       "td, th { border: 1px solid #ccc; padding: 2px 6px; text-align: right; white-space: nowrap; }\n"
       "th, td.text { text-align: left; }\n"
       "td.over { background: #fdd; color: #900; font-weight: bold; }\n"
       "svg text { font-family: sans-serif; font-size: 13px; }\n"
       ".scroll { overflow-x: auto; }\nimg { max-width: 100%; }\n</style>\n</head>\n<body>\n<h1>"
    << html_escaped(title) << "</h1>\n<p>Peaks at exact extrema, rounded to four digits, with their share of the "
    << "limit; cells over a limit are marked. Every figure at full precision: <a href=\"report.csv\">report.csv</a>."
    << "</p>\n<h2>Duration</h2>\n" << duration_chart(rows);

  h << "<h2>Overview</h2>\n<div class=\"scroll\">\n<table>\n<tr><th>profile</th><th>status</th><th>duration [s]</th>"
    << "<th>velocity, worst joint</th><th>acceleration</th><th>jerk</th>";
  if (with_torque) h << "<th>torque</th>";
  if (with_tracking) h << "<th>largest |error| [" << units << "]</th><th>energy [J]</th>";
  const bool with_contact = with_tracking && has_contact_figures(rows);
  if (with_contact)
    h << "<th>largest force error [N]</th><th>largest error along the surface [m]</th><th>contact losses</th>";
  h << "<th>note</th></tr>\n";
  for (const ComparisonRow& r : rows) {
    h << "<tr>" << text_cell(r.profile) << text_cell(r.status);
    const int figures = 4 + (with_torque ? 1 : 0) + (with_tracking ? 2 : 0) + (with_contact ? 3 : 0);
    if (!r.summary) {
      for (int c = 0; c < figures; ++c) h << "<td></td>";
    } else {
      const TrajectorySummary& s = *r.summary;
      h << cell(rounded(s.duration)) << worst_cell(s.ratio_velocity, limits.velocity)
        << worst_cell(s.ratio_acceleration, limits.acceleration) << worst_cell(s.ratio_jerk, limits.jerk);
      if (with_torque) h << (r.torque ? worst_cell(r.torque->ratio, r.torque->limit) : "<td></td>");
      if (with_tracking) {
        h << (r.tracking ? cell(rounded(scale * r.tracking->max_error.maxCoeff())) + cell(rounded(r.tracking->energy))
                         : "<td></td><td></td>");
      }
      if (with_contact) {
        const std::optional<ContactFigures> c = r.tracking ? r.tracking->contact : std::nullopt;
        h << (c ? cell(rounded(c->force_max_error)) + cell(rounded(c->free_max_error)) +
                      cell(std::to_string(c->contact_losses))
                : "<td></td><td></td><td></td>");
      }
    }
    h << text_cell(r.note) << "</tr>\n";
  }
  h << "</table>\n</div>\n";

  h << "<h2>Per joint</h2>\n<div class=\"scroll\">\n<table>\n<tr><th>profile</th><th>joint</th><th>|v| [" << units
    << "/s]</th><th>|a| [" << units << "/s^2]</th><th>|j| [" << units << "/s^3]</th><th>rms a [" << units
    << "/s^2]</th>";
  if (with_torque) h << "<th>|tau| [N m]</th>";
  if (with_tracking) h << "<th>rms error [" << units << "]</th><th>max error [" << units << "]</th>";
  h << "</tr>\n";
  for (const ComparisonRow& r : rows) {
    if (!r.summary) continue;
    const TrajectorySummary& s = *r.summary;
    for (int i = 0; i < n; ++i) {
      h << "<tr>";
      if (i == 0) h << text_cell(r.profile, n);
      h << "<td>" << i + 1 << "</td>" << peak_cell(scale * s.peak_velocity[i], s.ratio_velocity[i], limits.velocity[i])
        << peak_cell(scale * s.peak_acceleration[i], s.ratio_acceleration[i], limits.acceleration[i])
        << peak_cell(scale * s.peak_jerk[i], s.ratio_jerk[i], limits.jerk[i])
        << cell(rounded(scale * s.rms_acceleration[i]));
      if (with_torque) {
        h << (r.torque ? peak_cell(r.torque->peak[i], r.torque->ratio[i], r.torque->limit[i]) : "<td></td>");
      }
      if (with_tracking) {
        h << (r.tracking ? cell(rounded(scale * r.tracking->rms_error[i])) +
                               cell(rounded(scale * r.tracking->max_error[i]))
                         : "<td></td><td></td>");
      }
      h << "</tr>\n";
    }
  }
  h << "</table>\n</div>\n";

  if (plots.empty()) h << "<p>No plots (gnuplot was not found or failed; see the command's messages).</p>\n";
  for (const std::string& plot : plots) {
    h << "<h2>" << html_escaped(plot.substr(0, plot.rfind('.'))) << "</h2>\n<img src=\"" << html_escaped(plot)
      << "\" alt=\"" << html_escaped(plot) << "\">\n";
  }
  h << "</body>\n</html>\n";
  return h.str();
}

}  // namespace trajan::io
