#pragma once

// Trajectory CSV (DESIGN.md): a header, then one row per sample, numbers in the shortest form that reads back to
// the same double.

#include <map>
#include <string>
#include <vector>

#include "trajan/core/piecewise_polynomial.h"
#include "trajan/io/text_file.h"
#include "trajan/lie/se3_trajectory.h"

namespace trajan::io {

// t,q1..qn,qd1..qdn,qdd1..qddn,qddd1..qdddn
std::string trajectory_csv(const TrajectorySamples& samples);
// t,x,y,z,qw,qx,qy,qz,wx,wy,wz,ax,ay,az (body angular velocity and acceleration)
std::string pose_csv(const PoseSamples& samples);

// A numeric CSV read by column name, in any order (DESIGN.md: readers take the columns they need by name).
struct CsvTable {
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> columns;
  // The column, or InvalidInput naming the source and the missing column.
  const std::vector<double>& column(const std::string& name) const;
  std::string source;
};

// Throws InvalidInput naming source, line and column for a ragged row, a duplicate name or a cell that is not a
// number.
CsvTable parse_csv(const std::string& text, const std::string& source);

// Reads and parses a CSV file; `what` names it in the message when it cannot be opened ("the log"). Files above
// max_bytes are refused before they are read (text_file.h).
CsvTable load_csv(const std::string& path, const std::string& what, std::uintmax_t max_bytes = kMaxDataBytes);

// The shortest decimal text that reads back to exactly x ("inf" and "nan" for those).
std::string format_number(double x);

}  // namespace trajan::io
