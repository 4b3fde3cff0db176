#include "mesofrac/identify/measured_means.hpp"

#include <cmath>
#include <sstream>

#include "mesofrac/input/input_error.hpp"

namespace mesofrac::identify {

namespace {

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string f;
  while (std::getline(s, f, ',')) {
    const auto a = f.find_first_not_of(" \t\r\"");
    const auto b = f.find_last_not_of(" \t\r\"");
    out.push_back(a == std::string::npos ? std::string() : f.substr(a, b - a + 1));
  }
  return out;
}

double positiveNumber(const std::string& text, const std::string& where) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(v > 0) || !std::isfinite(v)) throw input::InputError(where, "'" + text + "'", "a number > 0");
  return v;
}

}  // namespace

std::vector<MeasuredMean> parseMeasuredMeans(const std::string& text, const std::string& name) {
  std::vector<MeasuredMean> out;
  std::stringstream in(text);
  std::string line;
  int number = 0;
  bool header = true;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    if (header) {  // the first line names the columns
      header = false;
      continue;
    }
    const std::vector<std::string> f = fields(line);
    const std::string where = name + " line " + std::to_string(number);
    if (f.size() != 4)
      throw input::InputError(where, "'" + line + "'", "4 columns: geometry, mean_peak_load, mean_area, count");
    MeasuredMean m;
    m.geometry = f[0];
    if (m.geometry.empty()) throw input::InputError(where + " column 1", "''", "a geometry name");
    m.peakLoad = positiveNumber(f[1], where + " column 2");
    m.area = positiveNumber(f[2], where + " column 3");
    m.count = static_cast<int>(positiveNumber(f[3], where + " column 4"));
    for (const MeasuredMean& other : out)
      if (other.geometry == m.geometry) throw input::InputError(where + " column 1", "'" + m.geometry + "'", "each geometry once");
    out.push_back(m);
  }
  if (out.empty()) throw input::InputError(name, "no rows", "a header line and one row per geometry");
  return out;
}

}  // namespace mesofrac::identify
