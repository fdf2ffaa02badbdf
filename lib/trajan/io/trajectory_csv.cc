#include "trajan/io/trajectory_csv.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/io/text_file.h"

namespace trajan::io {
namespace {

void append_number(std::string& out, double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  out.append(buffer, result.ptr);
}

void append_row(std::string& out, const Eigen::MatrixXd& m, int row) {
  for (int c = 0; c < m.cols(); ++c) {
    out += ',';
    append_number(out, m(row, c));
  }
}

}  // namespace

std::string format_number(double x) {
  std::string s;
  append_number(s, x);
  return s;
}

std::string trajectory_csv(const TrajectorySamples& s) {
  const int joints = static_cast<int>(s.derivative[0].cols());
  std::string out = "t";
  for (const char* prefix : {"q", "qd", "qdd", "qddd"}) {
    for (int i = 1; i <= joints; ++i) out += "," + std::string(prefix) + std::to_string(i);
  }
  out += '\n';
  out.reserve(out.size() + static_cast<std::size_t>(s.t.size()) * (1 + 4 * joints) * 22);
  for (int n = 0; n < s.t.size(); ++n) {
    append_number(out, s.t[n]);
    for (const Eigen::MatrixXd& d : s.derivative) append_row(out, d, n);
    out += '\n';
  }
  return out;
}

std::string pose_csv(const PoseSamples& s) {
  std::string out = "t,x,y,z,qw,qx,qy,qz,wx,wy,wz,ax,ay,az\n";
  for (int n = 0; n < s.t.size(); ++n) {
    append_number(out, s.t[n]);
    append_row(out, s.position, n);
    append_row(out, s.quaternion, n);
    append_row(out, s.body_velocity, n);
    append_row(out, s.body_acceleration, n);
    out += '\n';
  }
  return out;
}

const std::vector<double>& CsvTable::column(const std::string& name) const {
  const auto it = columns.find(name);
  if (it == columns.end()) throw InvalidInput(source + ": no column '" + name + "'");
  return it->second;
}

CsvTable parse_csv(const std::string& text, const std::string& source) {
  CsvTable table;
  table.source = source;
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  auto split = [](const std::string& s) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream row(s);
    while (std::getline(row, cell, ',')) cells.push_back(cell);
    if (!s.empty() && s.back() == ',') cells.emplace_back();
    return cells;
  };
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    if (table.names.empty()) {
      for (const std::string& name : cells) {
        if (table.columns.count(name)) {
          throw InvalidInput(source + ":" + std::to_string(line_number) + ": duplicate column '" + name + "'");
        }
        table.names.push_back(name);
        table.columns[name];
      }
      continue;
    }
    if (cells.size() != table.names.size()) {
      std::ostringstream m;
      m << source << ":" << line_number << ": " << cells.size() << " cells; the header has " << table.names.size();
      throw InvalidInput(m.str());
    }
    for (std::size_t c = 0; c < cells.size(); ++c) {
      double value = 0.0;
      const char* begin = cells[c].data();
      const char* end = begin + cells[c].size();
      const auto result = std::from_chars(begin, end, value);
      if (result.ec != std::errc() || result.ptr != end) {
        std::ostringstream m;
        m << source << ":" << line_number << ": column '" << table.names[c] << "': '" << cells[c]
          << "' is not a number";
        throw InvalidInput(m.str());
      }
      table.columns[table.names[c]].push_back(value);
    }
  }
  if (table.names.empty()) throw InvalidInput(source + ": empty CSV, no header");
  return table;
}

}  // namespace trajan::io

namespace trajan::io {

CsvTable load_csv(const std::string& path, const std::string& what, std::uintmax_t max_bytes) {
  return parse_csv(read_text_file(path, what, max_bytes), path);
}

}  // namespace trajan::io
