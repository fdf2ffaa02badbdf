#include "trajan/io/gcode.h"

#include <cctype>
#include <cmath>
#include <limits>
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

}  // namespace

Eigen::Matrix3d GcodePoint::rotation() const {
  return (Eigen::AngleAxisd(angles.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(angles.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(angles.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

std::vector<GcodePoint> parse_gcode(const std::string& text, const std::string& source) {
  std::vector<GcodePoint> points;
  double unit = kMillimetre, feed = 0.0;  // feed [m/s]
  bool incremental = false, oriented = false;
  int motion = -1;  // modal G0 / G1; -1 before the first
  Eigen::Vector3d position = Eigen::Vector3d::Zero(), angles = Eigen::Vector3d::Zero();
  std::istringstream lines(text);
  std::string raw;
  for (int number = 1; std::getline(lines, raw); ++number) {
    const std::string where = source + ":" + std::to_string(number);
    const std::string line = without_comments(raw, where);
    if (line.find_first_not_of(" \t\r") == std::string::npos || line.find_first_not_of(" \t\r%") == std::string::npos) {
      continue;
    }
    bool moves = false, ends = false;
    // Named axes move (to the value, or by it when incremental); the others keep their position.
    Eigen::Vector3d target = position, turn = angles;
    for (const Word& w : words_of(line, where)) {
      const auto integer = [&] {
        // Range first: converting a double outside int's range is undefined (found by fuzzing: G3.3e96).
        if (w.value != std::floor(w.value) || std::abs(w.value) > 1e6) {
          throw InvalidInput(where + ": word '" + w.text + "' must be an integer code");
        }
        return static_cast<int>(w.value);
      };
      switch (w.letter) {
        case 'N': break;  // line number
        case 'G':
          switch (integer()) {
            case 0: motion = 0; break;
            case 1: motion = 1; break;
            case 17: case 94: break;  // XY plane, feed per minute: the subset's assumptions
            case 20: unit = kInch; break;
            case 21: unit = kMillimetre; break;
            case 90: incremental = false; break;
            case 91: incremental = true; break;
            default:
              throw InvalidInput(where + ": word '" + w.text +
                                 "' is not supported (G0, G1, G17, G20, G21, G90, G91, G94; no arcs or cycles)");
          }
          break;
        case 'M':
          if (integer() != 2 && integer() != 30) {
            throw InvalidInput(where + ": word '" + w.text + "' is not supported (M2 and M30 end the program)");
          }
          ends = true;
          break;
        case 'F':
          if (!(w.value > 0.0)) throw InvalidInput(where + ": feed '" + w.text + "' must be positive");
          feed = w.value * unit / 60.0;
          break;
        case 'X': case 'Y': case 'Z':
          target[w.letter - 'X'] = w.value * unit + (incremental ? position[w.letter - 'X'] : 0.0);
          moves = true;
          break;
        case 'A': case 'B': case 'C':
          turn[w.letter - 'A'] = w.value * M_PI / 180.0 + (incremental ? angles[w.letter - 'A'] : 0.0);
          oriented = moves = true;
          break;
        default:
          throw InvalidInput(where + ": word '" + w.text + "' is not supported (N G M F X Y Z A B C)");
      }
    }
    if (moves) {
      if (motion < 0) throw InvalidInput(where + ": a move before any G0 or G1");
      if (motion == 1 && feed <= 0.0) throw InvalidInput(where + ": G1 move without a feed rate (F)");
      position = target;
      angles = turn;
      points.push_back({number, motion == 0, position, angles, oriented,
                        motion == 0 ? std::numeric_limits<double>::infinity() : feed});
    }
    if (ends) break;
  }
  if (points.empty()) throw InvalidInput(source + ": the program has no move");
  return points;
}

std::vector<GcodePoint> load_gcode(const std::string& path) {
  return parse_gcode(read_text_file(path, "the G-code file", kMaxDescriptionBytes), path);
}

}  // namespace trajan::io
