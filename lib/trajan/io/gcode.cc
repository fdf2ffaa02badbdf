#include "trajan/io/gcode.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/io/text_file.h"

namespace trajan::io {
namespace {

constexpr double kMillimetre = 1e-3, kInch = 25.4e-3;  // [m]

// The line without its comments: ( ... ) anywhere, ; to the end.
std::string without_comments(const std::string& line, const std::string& where) {
  std::string out;
  bool in_paren = false;
  for (char c : line) {
    if (in_paren) {
      in_paren = c != ')';
    } else if (c == '(') {
      in_paren = true;
    } else if (c == ';') {
      break;
    } else {
      out += c;
    }
  }
  if (in_paren) throw InvalidInput(where + ": a comment '(' is not closed on its line");
  return out;
}

struct Word {
  char letter;
  double value;
  std::string text;  // as written, for messages
};

std::vector<Word> words_of(const std::string& line, const std::string& where) {
  std::vector<Word> words;
  std::size_t i = 0;
  while (i < line.size()) {
    if (std::isspace(static_cast<unsigned char>(line[i]))) {
      ++i;
      continue;
    }
    const char letter = static_cast<char>(std::toupper(static_cast<unsigned char>(line[i])));
    if (!std::isalpha(static_cast<unsigned char>(letter))) {
      throw InvalidInput(where + ": '" + line.substr(i) + "' does not start with a word letter");
    }
    std::size_t j = i + 1;
    while (j < line.size() && std::isspace(static_cast<unsigned char>(line[j]))) ++j;
    std::size_t end = j;
    while (end < line.size() && (std::isdigit(static_cast<unsigned char>(line[end])) || line[end] == '.' ||
                                 line[end] == '-' || line[end] == '+')) {
      ++end;
    }
    const std::string number = line.substr(j, end - j);
    const std::string text = std::string(1, letter) + number;
    std::istringstream in(number);
    double value = 0.0;
    if (number.empty() || !(in >> value) || !in.eof() || !std::isfinite(value)) {
      throw InvalidInput(where + ": word '" + text + "' has no valid number");
    }
    words.push_back({letter, value, text});
    i = end;
  }
  return words;
}

// The parser's modal state and the points it emits.
class Interpreter {
 public:
  Interpreter(std::string source, const GcodeSettings& settings) : source_(std::move(source)), settings_(settings) {}

  // One line; false after a program end.
  bool line(int number, const std::string& raw) {
    number_ = number;
    where_ = source_ + ":" + std::to_string(number);
    const std::string text = without_comments(raw, where_);
    if (text.find_first_not_of(" \t\r%") == std::string::npos) return true;
    std::vector<Word> words = words_of(text, where_);
    std::map<char, const Word*> value;  // the axis and parameter words of the line
    std::vector<const Word*> g, m;
    for (const Word& w : words) {
      if (w.letter == 'G') {
        g.push_back(&w);
      } else if (w.letter == 'M') {
        m.push_back(&w);
      } else if (w.letter == 'N') {
        continue;
      } else if (w.letter == 'O') {
        event("program number " + w.text);
      } else if (std::string("XYZABCIJKRPFSTHQ").find(w.letter) != std::string::npos) {
        if (value.count(w.letter)) fail(w, "appears twice on the line");
        value[w.letter] = &w;
      } else {
        fail(w, "is not supported (RS-274/NGC words N O G M F S T H X Y Z A B C I J K R P)");
      }
    }
    // LinuxCNC's order of execution: feed, spindle speed, tool, tool change, spindle, coolant, dwell, modes,
    // motion, stops.
    if (value.count('F')) {
      if (!(value['F']->value > 0.0)) fail(*value['F'], "must be positive (a feed rate)");
      feed_number_ = value['F']->value;  // in the length unit in force at each move
    }
    if (value.count('S')) {
      if (!(value['S']->value >= 0.0)) fail(*value['S'], "must be >= 0 (a spindle speed)");
      event("spindle speed " + value['S']->text);
    }
    if (value.count('T')) event("tool " + value['T']->text + " selected");
    bool dwell = false, stop = false, end = false;
    int motion = -1;
    for (const Word* w : m) {
      switch (integer(*w)) {
        case 0: case 1: stop = true; event(w->text + " program stop: the tool stops here"); break;
        case 2: case 30: end = true; event(w->text + " program end"); break;
        case 3: event("spindle clockwise (M3)"); break;
        case 4: event("spindle counter-clockwise (M4)"); break;
        case 5: event("spindle stop (M5)"); break;
        case 6: event("tool change (M6)" + (value.count('T') ? " to " + value['T']->text : std::string())); break;
        case 7: event("mist coolant on (M7)"); break;
        case 8: event("flood coolant on (M8)"); break;
        case 9: event("coolant off (M9)"); break;
        default: fail(*w, "is not supported (M0 M1 M2 M3 M4 M5 M6 M7 M8 M9 M30)");
      }
    }
    for (const Word* w : g) {
      const double code = w->value;
      if (code == 4) {
        dwell = true;
      } else if (code == 17 || code == 18 || code == 19) {
        plane_ = static_cast<int>(code);
      } else if (code == 20 || code == 21) {
        unit_ = code == 20 ? kInch : kMillimetre;
      } else if (code == 40 || code == 94 || code == 61 || code == 64) {
        // cutter compensation off, feed per minute, exact path or blending: the points are followed as given
      } else if (code == 41 || code == 42) {
        fail(*w, "(cutter radius compensation) cannot be honoured: the path would depend on a tool radius; "
                 "post-process the program without it");
      } else if (code == 93 || code == 95) {
        fail(*w, "(inverse-time or per-revolution feed) is not supported: feeds are per minute (G94)");
      } else if (code == 43) {
        if (!value.count('H')) fail(*w, "needs H, the tool number of its length offset");
        const int h = integer(*value['H']);
        const auto length = settings_.tool_lengths.find(h);
        if (length == settings_.tool_lengths.end()) {
          fail(*value['H'], "has no tool length: give it in the problem's tools: section (tools: {" +
                                std::to_string(h) + ": {length: ...}})");
        }
        tool_length_ = length->second;
      } else if (code == 49) {
        tool_length_ = 0.0;
      } else if (code >= 54 && code <= 59 && code == std::floor(code)) {
        const auto offset = settings_.work_offsets.find(static_cast<int>(code));
        if (offset == settings_.work_offsets.end()) {
          fail(*w, "is a work offset the problem does not give (work_offsets: {" + w->text + ": [x, y, z]})");
        }
        work_offset_ = offset->second;
      } else if (code == 80) {
        if (motion_ == 81 || motion_ == 82) motion_ = -1;
      } else if (code == 90 || code == 91) {
        incremental_ = code == 91;
      } else if (code == 98 || code == 99) {
        retract_to_initial_ = code == 98;
      } else if (code == 0 || code == 1 || code == 2 || code == 3 || code == 81 || code == 82) {
        motion = static_cast<int>(code);
      } else {
        fail(*w, "is not supported (G0 G1 G2 G3 G4 G17 G18 G19 G20 G21 G40 G43 G49 G54-G59 G80 G81 G82 G90 G91 "
                 "G94 G98 G99)");
      }
    }
    if (dwell) {
      if (!value.count('P') || !(value['P']->value >= 0.0)) fail(*g.front(), "needs P, the dwell in seconds (>= 0)");
      stop_here(value['P']->value, "dwell " + value['P']->text + " s (G4)");
    }
    if (motion >= 0) {
      if ((motion == 81 || motion == 82) && motion != motion_) initial_z_ = position_.z();
      motion_ = motion;
    }
    check_parameters(value, g);
    move(value, dwell);
    if (stop) stop_here(0.0, "");
    return !end;
  }

  GcodeProgram finish() {
    if (program_.points.empty()) throw InvalidInput(source_ + ": the program has no move");
    return std::move(program_);
  }

 private:
  [[noreturn]] void fail(const Word& w, const std::string& why) const {
    throw InvalidInput(where_ + ": word '" + w.text + "' " + why);
  }

  // Parameter words the line's codes do not read would be silently lost.
  void check_parameters(std::map<char, const Word*>& value, const std::vector<const Word*>& g) const {
    const auto has = [&](double code) {
      return std::any_of(g.begin(), g.end(), [&](const Word* w) { return w->value == code; });
    };
    const bool arc = motion_ == 2 || motion_ == 3, cycle = motion_ == 81 || motion_ == 82;
    if (value.count('Q')) fail(*value['Q'], "(a peck increment) is for G83 peck drilling, which is not expanded");
    if (value.count('H') && !has(43)) fail(*value['H'], "is read by G43 only");
    for (char letter : {'I', 'J', 'K'}) {
      if (value.count(letter) && !arc) fail(*value[letter], "is an arc centre offset: it needs G2 or G3");
    }
    if (value.count('R') && !arc && !cycle) fail(*value['R'], "is read by arcs (G2 G3) and cycles (G81 G82) only");
    if (value.count('P') && !has(4) && !has(64) && motion_ != 82) {
      fail(*value['P'], "is read by G4, G64 and G82 only");
    }
  }

  int integer(const Word& w) const {
    // Range first: converting a double outside int's range is undefined (found by fuzzing: G3.3e96).
    if (w.value != std::floor(w.value) || std::abs(w.value) > 1e6) fail(w, "must be an integer code");
    return static_cast<int>(w.value);
  }

  void event(const std::string& what) { program_.events.push_back({number_, program_.points.size(), what}); }

  // The tool rests at the last point for `seconds` (at the start: before the first move).
  void stop_here(double seconds, const std::string& what) {
    if (!what.empty()) event(what);
    if (program_.points.empty()) return;  // at rest before the first move anyway
    program_.points.back().stop = true;
    program_.points.back().dwell += seconds;
  }

  void emit(const Eigen::Vector3d& position, bool rapid) {
    if (!program_.points.empty() && program_.points.back().position == position + work_offset_ &&
        program_.points.back().angles == angles_) {
      position_ = position;
      return;  // no motion (a cycle starting at its clearance height): no second point in the same place
    }
    GcodePoint p;
    p.line = number_;
    p.rapid = rapid;
    p.position = position + work_offset_;
    p.angles = angles_;
    p.oriented = oriented_;
    p.feed = rapid ? std::numeric_limits<double>::infinity() : feed_number_ * unit_ / 60.0;
    p.tool_length = tool_length_;
    program_.points.push_back(p);
    position_ = position;
  }

  // The motion of the line, if it has axis words (or is a cycle repeated at a new position).
  void move(std::map<char, const Word*>& value, bool dwell) {
    const bool axes = value.count('X') || value.count('Y') || value.count('Z') || value.count('A') ||
                      value.count('B') || value.count('C');
    if (!axes) return;
    if (motion_ < 0) throw InvalidInput(where_ + ": a move before any G0, G1, G2, G3 or cycle");
    if (dwell) throw InvalidInput(where_ + ": G4 and a move on one line: put the dwell on its own line");
    Eigen::Vector3d target = position_;
    for (char axis : {'X', 'Y', 'Z'}) {
      if (value.count(axis)) {
        target[axis - 'X'] = value[axis]->value * unit_ + (incremental_ ? position_[axis - 'X'] : 0.0);
      }
    }
    for (char axis : {'A', 'B', 'C'}) {
      if (value.count(axis)) {
        angles_[axis - 'A'] = value[axis]->value * M_PI / 180.0 + (incremental_ ? angles_[axis - 'A'] : 0.0);
        oriented_ = true;
      }
    }
    if (motion_ != 0 && !(feed_number_ > 0.0)) throw InvalidInput(where_ + ": a feed move without a feed rate (F)");
    if (motion_ == 0 || motion_ == 1) {
      emit(target, motion_ == 0);
    } else if (motion_ == 2 || motion_ == 3) {
      arc(target, value);
    } else {
      cycle(target, value);
    }
  }

  // The plane's axes (a, b) and its normal c, right-handed: G17 (X, Y; Z), G18 (Z, X; Y), G19 (Y, Z; X); and the
  // letters of the centre offsets along a and b.
  std::array<int, 3> plane_axes() const {
    if (plane_ == 18) return {2, 0, 1};
    if (plane_ == 19) return {1, 2, 0};
    return {0, 1, 2};
  }

  void arc(const Eigen::Vector3d& target, std::map<char, const Word*>& value) {
    const std::array<int, 3> ax = plane_axes();
    const char offset_letter[3] = {'I', 'J', 'K'};
    const Eigen::Vector2d start(position_[ax[0]], position_[ax[1]]), end(target[ax[0]], target[ax[1]]);
    const bool clockwise = motion_ == 2;
    Eigen::Vector2d centre;
    if (value.count('R')) {
      const double r = value['R']->value * unit_, chord = (end - start).norm();
      if (!(chord > 0.0)) fail(*value['R'], "cannot define a full circle (give I J K)");
      if (chord > 2.0 * std::abs(r) * (1.0 + 1e-9)) fail(*value['R'], "is shorter than half the chord to the end point");
      const Eigen::Vector2d mid = 0.5 * (start + end), along = (end - start) / chord, left(-along.y(), along.x());
      const double h = std::sqrt(std::max(r * r - 0.25 * chord * chord, 0.0));
      // The short arc (R > 0) turns about a centre on its inside: left of the chord for G3, right for G2.
      centre = mid + ((clockwise == (r > 0.0)) ? -h : h) * left;
    } else {
      const char a = offset_letter[ax[0]], b = offset_letter[ax[1]];
      if (!value.count(a) && !value.count(b)) {
        throw InvalidInput(where_ + ": G" + std::to_string(motion_) + " needs " + a + " " + b +
                           " (the centre) or R in plane G" + std::to_string(plane_));
      }
      const Eigen::Vector2d offset(value.count(a) ? value[a]->value * unit_ : 0.0,
                                   value.count(b) ? value[b]->value * unit_ : 0.0);
      centre = start + offset;
      const double r0 = offset.norm(), r1 = (end - centre).norm();
      // LinuxCNC's rule: the end must lie on the circle within 0.002 mm, or 0.1 % of the radius if more.
      if (std::abs(r1 - r0) > std::max(2e-6, 1e-3 * r0)) {
        std::ostringstream m;
        m << where_ << ": the arc's end is " << std::abs(r1 - r0) * 1e3 << " mm off its circle (radius " << r0 * 1e3
          << " mm from the start, " << r1 * 1e3 << " mm to the end)";
        throw InvalidInput(m.str());
      }
    }
    const double radius = (start - centre).norm();
    if (!(radius > 0.0)) throw InvalidInput(where_ + ": the arc has zero radius");
    const double from = std::atan2(start.y() - centre.y(), start.x() - centre.x());
    const double to = std::atan2(end.y() - centre.y(), end.x() - centre.x());
    double sweep = to - from;
    if (clockwise) {
      while (sweep >= -1e-12) sweep -= 2.0 * M_PI;  // a full turn when start == end
    } else {
      while (sweep <= 1e-12) sweep += 2.0 * M_PI;
    }
    if (std::abs(sweep) > 2.0 * M_PI) sweep += clockwise ? 2.0 * M_PI : -2.0 * M_PI;
    // Chords within the tolerance of the circle: each subtends at most 2 acos(1 - tol / r).
    const double tolerance = std::min(settings_.arc_tolerance, radius);
    const double step = 2.0 * std::acos(1.0 - tolerance / radius);
    const double needed = std::ceil(std::abs(sweep) / step - 1e-9);  // a double first: it may not fit an int
    if (!(needed <= 1e6)) throw InvalidInput(where_ + ": the arc needs more than 1,000,000 points at the tolerance");
    const int pieces = std::max(1, static_cast<int>(needed));
    const Eigen::Vector3d from_position = position_;
    Eigen::Vector3d centre3 = Eigen::Vector3d::Zero();
    centre3[ax[0]] = centre.x();
    centre3[ax[1]] = centre.y();
    for (int k = 1; k <= pieces; ++k) {
      const double u = static_cast<double>(k) / pieces, angle = from + u * sweep;
      Eigen::Vector3d p = target;
      if (k < pieces) {
        p[ax[0]] = centre.x() + radius * std::cos(angle);
        p[ax[1]] = centre.y() + radius * std::sin(angle);
        p[ax[2]] = from_position[ax[2]] + u * (target[ax[2]] - from_position[ax[2]]);  // helical
      }
      const std::size_t before = program_.points.size();
      emit(p, false);
      if (program_.points.size() > before) {
        GcodePoint& emitted = program_.points.back();
        emitted.arc_normal_axis = ax[2];
        emitted.arc_centre = centre3 + work_offset_;
        emitted.arc_radius = radius;
      }
    }
  }

  // G81 / G82 at (X, Y): to the hole at the clearance, down to R (rapid) and Z (feed), dwell (G82), back up (rapid)
  // to R (G99) or to the height the cycle started at (G98).
  void cycle(const Eigen::Vector3d& target, std::map<char, const Word*>& value) {
    if (incremental_) throw InvalidInput(where_ + ": canned cycles are expanded in absolute mode (G90) only");
    if (value.count('R')) retract_plane_ = value['R']->value * unit_;
    if (value.count('Z')) cycle_depth_ = target.z();
    if (value.count('P')) {
      if (!(value['P']->value >= 0.0)) fail(*value['P'], "must be >= 0 (the dwell at the bottom, in seconds)");
      cycle_dwell_ = value['P']->value;
    }
    if (!retract_plane_ || !cycle_depth_) {
      throw InvalidInput(where_ + ": G" + std::to_string(motion_) + " needs R (the retract plane) and Z (the depth)");
    }
    if (plane_ != 17) throw InvalidInput(where_ + ": canned cycles are expanded in plane G17 only");
    const double r = *retract_plane_, bottom = *cycle_depth_;
    Eigen::Vector3d p = position_;
    if (p.z() < r) emit({p.x(), p.y(), r}, true);
    emit({target.x(), target.y(), std::max(position_.z(), r)}, true);
    emit({target.x(), target.y(), r}, true);
    emit({target.x(), target.y(), bottom}, false);
    if (motion_ == 82) stop_here(cycle_dwell_, "dwell " + std::to_string(cycle_dwell_) + " s at the bottom (G82)");
    emit({target.x(), target.y(), retract_to_initial_ ? std::max(initial_z_, r) : r}, true);
  }

  std::string source_, where_;
  const GcodeSettings& settings_;
  int number_ = 0;
  GcodeProgram program_;
  double unit_ = kMillimetre, feed_number_ = 0.0;  // F as written [length unit / min]
  bool incremental_ = false, oriented_ = false, retract_to_initial_ = true;
  int motion_ = -1, plane_ = 17;  // modal motion (G0 G1 G2 G3 G81 G82); -1 before the first
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero(), angles_ = Eigen::Vector3d::Zero();  // program coordinates
  Eigen::Vector3d work_offset_ = Eigen::Vector3d::Zero();
  double tool_length_ = 0.0, initial_z_ = 0.0, cycle_dwell_ = 0.0;
  std::optional<double> retract_plane_, cycle_depth_;
};

}  // namespace

Eigen::Matrix3d GcodePoint::rotation() const {
  return (Eigen::AngleAxisd(angles.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(angles.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(angles.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

GcodeProgram parse_gcode(const std::string& text, const std::string& source, const GcodeSettings& settings) {
  Interpreter interpreter(source, settings);
  std::istringstream lines(text);
  std::string raw;
  for (int number = 1; std::getline(lines, raw); ++number) {
    if (!interpreter.line(number, raw)) break;
  }
  return interpreter.finish();
}

GcodeProgram load_gcode(const std::string& path, const GcodeSettings& settings) {
  return parse_gcode(read_text_file(path, "the G-code file", kMaxDescriptionBytes), path, settings);
}

}  // namespace trajan::io
