#include "trajan/io/comparison_report.h"

#include <cmath>
#include <sstream>

#include "trajan/io/trajectory_csv.h"

namespace trajan::io {
namespace {

// A CSV field: quoted (quotes doubled) when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// The table as header names and rows of cells (empty cells where a row has no figures).
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

Table table_of(const std::vector<ComparisonRow>& rows, const JointLimits& limits, bool with_torque,
               bool with_tracking) {
  const int n = limits.num_joints();
  Table t;
  t.header = {"profile", "status", "duration"};
  const auto per_joint = [&](std::initializer_list<const char*> names) {
    for (int i = 1; i <= n; ++i) {
      for (const char* name : names) t.header.push_back(name + std::to_string(i));
    }
  };
  per_joint({"peak_v", "peak_a", "peak_j", "ratio_v", "ratio_a", "ratio_j"});
  t.header.push_back("max_violation");
  per_joint({"jerk_integral", "jerk_normalised", "rms_a"});
  if (with_torque) per_joint({"peak_tau", "ratio_tau"});
  const bool with_contact = with_tracking && has_contact_figures(rows);
  if (with_tracking) {
    per_joint({"rms_error", "max_error"});
    t.header.push_back("energy");
  }
  if (with_contact) {
    for (const char* name : {"force_rms_error", "force_max_error", "free_max_error", "contact_losses"}) {
      t.header.push_back(name);
    }
  }
  t.header.push_back("note");
  for (const ComparisonRow& row : rows) {
    std::vector<std::string> cells{row.profile, row.status};
    const std::size_t figures = t.header.size() - 3;  // between status and note
    if (!row.summary) {
      cells.resize(cells.size() + figures);
    } else {
      const TrajectorySummary& s = *row.summary;
      cells.push_back(format_number(s.duration));
      for (int i = 0; i < n; ++i) {
        for (double x : {s.peak_velocity[i], s.peak_acceleration[i], s.peak_jerk[i], s.ratio_velocity[i],
                         s.ratio_acceleration[i], s.ratio_jerk[i]}) {
          cells.push_back(format_number(x));
        }
      }
      cells.push_back(format_number(s.max_violation));
      for (int i = 0; i < n; ++i) {
        const double jmax = limits.jerk[i];
        cells.push_back(format_number(s.jerk_integral[i]));
        cells.push_back(std::isfinite(jmax) ? format_number(s.jerk_integral[i] / (jmax * jmax)) : "");
        cells.push_back(format_number(s.rms_acceleration[i]));
      }
      for (int i = 0; with_torque && i < n; ++i) {
        cells.push_back(row.torque ? format_number(row.torque->peak[i]) : "");
        cells.push_back(row.torque ? format_number(row.torque->ratio[i]) : "");
      }
      if (with_tracking) {
        for (int i = 0; i < n; ++i) {
          cells.push_back(row.tracking ? format_number(row.tracking->rms_error[i]) : "");
          cells.push_back(row.tracking ? format_number(row.tracking->max_error[i]) : "");
        }
        cells.push_back(row.tracking ? format_number(row.tracking->energy) : "");
      }
      if (with_contact) {
        const std::optional<ContactFigures> c = row.tracking ? row.tracking->contact : std::nullopt;
        for (double x : {c ? c->force_rms_error : NAN, c ? c->force_max_error : NAN, c ? c->free_max_error : NAN}) {
          cells.push_back(c ? format_number(x) : "");
        }
        cells.push_back(c ? std::to_string(c->contact_losses) : "");
      }
    }
    cells.push_back(row.note);
    t.rows.push_back(std::move(cells));
  }
  return t;
}

}  // namespace

bool has_contact_figures(const std::vector<ComparisonRow>& rows) {
  for (const ComparisonRow& row : rows) {
    if (row.tracking && row.tracking->contact) return true;
  }
  return false;
}

std::string comparison_csv(const std::vector<ComparisonRow>& rows, const JointLimits& limits, bool with_torque,
                           bool with_tracking) {
  const Table t = table_of(rows, limits, with_torque, with_tracking);
  std::string out;
  const auto line = [&out](const std::vector<std::string>& cells) {
    for (std::size_t c = 0; c < cells.size(); ++c) out += (c ? "," : "") + csv_field(cells[c]);
    out += "\n";
  };
  line(t.header);
  for (const std::vector<std::string>& r : t.rows) line(r);
  return out;
}

}  // namespace trajan::io
