#pragma once
// A small RAII wrapper over the HDF5 C API: the few dataset and attribute kinds mesofrac
// result files need. Paths such as "/grid/counts" create their intermediate groups.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "mesofrac/io/output_error.hpp"

namespace mesofrac::io {

/// Thrown for any HDF5 failure; the message names the file and the object.
class Hdf5Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Hdf5File {
 public:
  enum class Mode { Create, ReadOnly };

  Hdf5File(const std::string& fileName, Mode mode);
  Hdf5File(const Hdf5File&) = delete;
  Hdf5File& operator=(const Hdf5File&) = delete;
  Hdf5File(Hdf5File&& other) noexcept;

  const std::string& fileName() const { return fileName_; }
  bool exists(const std::string& objectPath) const;
  bool hasAttribute(const std::string& objectPath, const std::string& name) const;

  // Row-major datasets; `dims` gives the extent of each dimension.
  void writeDoubles(const std::string& path, const double* data, const std::vector<std::size_t>& dims);
  void writeDoubles(const std::string& path, const std::vector<double>& data);
  void writeInt64s(const std::string& path, const std::int64_t* data, const std::vector<std::size_t>& dims);
  void writeInt64s(const std::string& path, const std::vector<std::int64_t>& data);
  void writeString(const std::string& path, const std::string& text);

  void writeAttribute(const std::string& objectPath, const std::string& name, const std::string& value);
  void writeAttribute(const std::string& objectPath, const std::string& name, double value);
  void writeAttribute(const std::string& objectPath, const std::string& name, std::int64_t value);

  std::vector<double> readDoubles(const std::string& path, std::vector<std::size_t>* dims = nullptr) const;
  std::vector<std::int64_t> readInt64s(const std::string& path, std::vector<std::size_t>* dims = nullptr) const;
  std::string readString(const std::string& path) const;
  std::string readStringAttribute(const std::string& objectPath, const std::string& name) const;
  double readDoubleAttribute(const std::string& objectPath, const std::string& name) const;
  std::int64_t readInt64Attribute(const std::string& objectPath, const std::string& name) const;

  /// Closes the file. A file being created is built in memory and written to disk only here, with
  /// every system error reported (a full disk: "No space left on device"); HDF5 itself never
  /// meets a failing disk, whose errors leave HDF5 1.10 in a state that crashes at exit.
  void close();
  /// The destructor closes a file opened for reading, and discards one being created that was not
  /// closed (an exception on the way): nothing is written then.
  ~Hdf5File();

 private:
  std::string fileName_;
  std::int64_t fileId_ = -1;  // hid_t, kept opaque so this header does not include hdf5.h
  bool creating_ = false;
};

}  // namespace mesofrac::io
