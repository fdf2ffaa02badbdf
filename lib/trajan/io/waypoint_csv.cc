#include "trajan/io/waypoint_csv.h"

#include "trajan/core/error.h"

namespace trajan::io {

std::vector<Waypoint> waypoints_from_csv(const CsvTable& table, double scale) {
  int joints = 0;
  while (table.columns.count("q" + std::to_string(joints + 1))) ++joints;
  if (joints == 0) throw InvalidInput(table.source + ": no column q1 (a waypoint CSV has q1..qn and optionally t)");
  const std::size_t rows = table.column("q1").size();
  if (rows < 2) throw InvalidInput(table.source + ": " + std::to_string(rows) + " rows; a problem needs a start and a goal");
  const bool timed = table.columns.count("t") > 0;
  std::vector<Waypoint> waypoints(rows);
  for (std::size_t k = 0; k < rows; ++k) {
    waypoints[k].q.resize(joints);
    for (int i = 0; i < joints; ++i) waypoints[k].q[i] = scale * table.column("q" + std::to_string(i + 1))[k];
    if (timed) {
      waypoints[k].t = table.column("t")[k];
      if (k > 0 && !(*waypoints[k].t > *waypoints[k - 1].t)) {
        throw InvalidInput(table.source + ": row " + std::to_string(k + 1) + " has t = " +
                           format_number(*waypoints[k].t) + ", not after the previous row's " +
                           format_number(*waypoints[k - 1].t));
      }
    }
  }
  return waypoints;
}

}  // namespace trajan::io
