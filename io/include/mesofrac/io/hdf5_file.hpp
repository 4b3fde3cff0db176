#pragma once
// A small RAII wrapper over the HDF5 C API: the few dataset and attribute kinds mesofrac
// result files need. Paths such as "/grid/counts" create their intermediate groups.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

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
  ~Hdf5File();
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

  /// Flushes and closes the file; called by the destructor too.
  void close();

 private:
  std::string fileName_;
  std::int64_t fileId_ = -1;  // hid_t, kept opaque so this header does not include hdf5.h
};

}  // namespace mesofrac::io
