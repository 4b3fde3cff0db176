#include "points_file.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "mesofrac/input/input_error.hpp"
#include "mesofrac/io/hdf5_file.hpp"
#include "mesofrac/io/regular_file.hpp"

namespace mesofrac::app {

namespace {
bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::vector<std::array<double, 3>> readHdf5(const std::string& fileName, const std::string& dataset,
                                            const std::string& keyPath) {
  std::vector<double> data;
  std::vector<std::size_t> dims;
  try {
    io::Hdf5File file(fileName, io::Hdf5File::Mode::ReadOnly);
    data = file.readDoubles(dataset, &dims);
  } catch (const io::Hdf5Error& e) {
    throw input::InputError(keyPath, "'" + fileName + "'", std::string("cannot read the points: ") + e.what());
  }
  if (dims.size() != 2 || dims[1] != 3)
    throw input::InputError(keyPath, "'" + fileName + "'", "the dataset " + dataset + " must have shape (n, 3)");
  std::vector<std::array<double, 3>> points(dims[0]);
  for (std::size_t i = 0; i < dims[0]; ++i)
    for (std::size_t d = 0; d < 3; ++d) points[i][d] = data[3 * i + d];
  return points;
}
}  // namespace

std::vector<std::array<double, 3>> readPointsFile(const std::string& fileName, const std::string& dataset,
                                                  const std::string& keyPath) {
  std::vector<std::array<double, 3>> points;
  if (endsWith(fileName, ".h5") || endsWith(fileName, ".hdf5")) {
    points = readHdf5(fileName, dataset, keyPath);
  } else {
    const std::string problem = io::regularFileProblem(fileName);
    if (!problem.empty()) throw input::InputError(keyPath, "'" + fileName + "'", problem);
    std::ifstream in(fileName);
    std::string line;
    int lineNumber = 0;
    while (std::getline(in, line)) {
      ++lineNumber;
      const auto hash = line.find('#');
      if (hash != std::string::npos) line.erase(hash);
      for (char& c : line)
        if (c == ',' || c == ';' || c == '\t') c = ' ';
      std::istringstream s(line);
      std::array<double, 3> p{};
      std::string extra;
      if (line.find_first_not_of(' ') == std::string::npos) continue;
      if (!(s >> p[0] >> p[1] >> p[2]) || (s >> extra))
        throw input::InputError(keyPath, "'" + fileName + "' line " + std::to_string(lineNumber),
                                "each line must hold exactly three numbers x y z (m)");
      points.push_back(p);
    }
  }
  for (std::size_t i = 0; i < points.size(); ++i)
    for (double x : points[i])
      if (!std::isfinite(x))
        throw input::InputError(keyPath, "'" + fileName + "' point " + std::to_string(i), "coordinates must be finite");
  if (points.empty()) throw input::InputError(keyPath, "'" + fileName + "'", "the file holds no points");
  return points;
}

}  // namespace mesofrac::app
