#include "trajan/io/log_csv.h"

#include <cmath>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/profiles/hermite_spline.h"

namespace trajan::io {
namespace {

void header(std::string& out, const char* prefix, int n) {
  for (int i = 1; i <= n; ++i) out += "," + std::string(prefix) + std::to_string(i);
}

void row(std::string& out, const Eigen::VectorXd& v) {
  for (int i = 0; i < v.size(); ++i) out += "," + format_number(v[i]);
}

std::vector<Eigen::VectorXd> rows_of(const Eigen::MatrixXd& m) {
  std::vector<Eigen::VectorXd> rows;
  for (int k = 0; k < m.rows(); ++k) rows.emplace_back(m.row(k).transpose());
  return rows;
}

}  // namespace

std::string log_csv(const SimulationLog& log) {
  const int n = log.q.empty() ? 0 : static_cast<int>(log.q.front().size());
  std::string out = "t";
  for (const char* prefix : {"q", "qd", "qdd", "tau", "qdes", "e"}) header(out, prefix, n);
  const bool contact = !log.force.empty();
  const bool rigid = contact && std::isfinite(log.multiplier.front());
  if (contact) out += ",fx,fy,fz,fdx,fdy,fdz,distance,force_error,free_error";
  if (rigid) out += ",lambda";
  out += '\n';
  for (std::size_t k = 0; k < log.t.size(); ++k) {
    out += format_number(log.t[k]);
    for (const Eigen::VectorXd* v : {&log.q[k], &log.qd[k], &log.qdd[k], &log.tau[k], &log.q_desired[k]}) row(out, *v);
    row(out, log.q_desired[k] - log.q[k]);
    if (contact) {
      row(out, log.force[k]);
      row(out, log.force_desired[k]);
      for (double x : {log.distance[k], log.force_error[k], log.free_error[k]}) out += "," + format_number(x);
    }
    if (rigid) out += "," + format_number(log.multiplier[k]);
    out += '\n';
  }
  return out;
}

std::string torque_csv(const std::vector<double>& t, const std::vector<Eigen::VectorXd>& tau) {
  const int n = tau.empty() ? 0 : static_cast<int>(tau.front().size());
  std::string out = "t";
  header(out, "tau", n);
  out += '\n';
  for (std::size_t k = 0; k < t.size(); ++k) {
    out += format_number(t[k]);
    row(out, tau[k]);
    out += '\n';
  }
  return out;
}

JointSamples read_joint_samples(const CsvTable& table, bool need_velocity, bool need_acceleration) {
  int n = 0;
  while (table.columns.count("q" + std::to_string(n + 1))) ++n;
  if (n == 0) throw InvalidInput(table.source + ": no joint columns q1, q2, ...");
  JointSamples s;
  s.t = table.column("t");
  const std::size_t rows = s.t.size();
  if (rows < 2) throw InvalidInput(table.source + ": needs at least two samples");
  for (std::size_t k = 0; k < rows; ++k) {
    if (!std::isfinite(s.t[k]) || (k > 0 && !(s.t[k] > s.t[k - 1]))) {
      std::ostringstream m;
      m << table.source << ":" << k + 2 << ": column 't': " << s.t[k] << " must be finite and later than the row before";
      throw InvalidInput(m.str());
    }
  }
  auto block = [&](const char* prefix, bool required) {
    Eigen::MatrixXd m;
    const bool present = table.columns.count(std::string(prefix) + "1") > 0;
    if (!present && !required) return m;
    m.resize(static_cast<int>(rows), n);
    for (int i = 0; i < n; ++i) {
      const std::string name = std::string(prefix) + std::to_string(i + 1);
      const std::vector<double>& c = table.column(name);
      for (std::size_t k = 0; k < rows; ++k) {
        if (!std::isfinite(c[k])) {
          std::ostringstream msg;
          msg << table.source << ":" << k + 2 << ": column '" << name << "' is " << c[k] << ": must be finite";
          throw InvalidInput(msg.str());
        }
        m(static_cast<int>(k), i) = c[k];
      }
    }
    return m;
  };
  s.q = block("q", true);
  s.qd = block("qd", need_velocity);
  s.qdd = block("qdd", need_acceleration);
  return s;
}

PiecewisePolynomial interpolate_samples(const JointSamples& s) {
  if (s.qd.size() == 0) throw InvalidInput("interpolating samples needs the velocity columns qd1..qdn");
  if (s.qdd.size() == 0) return hermite_segments(1, s.t, rows_of(s.q), rows_of(s.qd));
  return hermite_segments(2, s.t, rows_of(s.q), rows_of(s.qd), rows_of(s.qdd));
}

}  // namespace trajan::io
