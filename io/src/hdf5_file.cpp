#include "mesofrac/io/hdf5_file.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <utility>

#include "mesofrac/io/atomic_output.hpp"

namespace mesofrac::io {
namespace {

// HDF5 prints its own error stack by default; mesofrac reports errors itself.
struct SilenceHdf5 {
  SilenceHdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
const SilenceHdf5 silenceHdf5;

// The operating system's reason in HDF5's error stack ("No space left on device"), if any.
herr_t findSystemReason(unsigned, const H5E_error2_t* error, void* data) {
  const std::string description = error->desc ? error->desc : "";
  const std::string marker = "error message = '";
  const auto at = description.find(marker);
  auto& reason = *static_cast<std::string*>(data);
  if (at != std::string::npos && reason.empty()) {
    const auto end = description.find('\'', at + marker.size());
    reason = description.substr(at + marker.size(), end == std::string::npos ? std::string::npos : end - at - marker.size());
  }
  return 0;
}

[[noreturn]] void fail(const std::string& what, const std::string& file) {
  std::string reason;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, findSystemReason, &reason);
  H5Eclear2(H5E_DEFAULT);
  throw Hdf5Error("HDF5: cannot " + what + " in '" + finalNameOf(file) + "'" + (reason.empty() ? "" : ": " + reason));
}

hid_t check(hid_t id, const std::string& what, const std::string& file) {
  if (id < 0) fail(what, file);
  return id;
}

void checkStatus(herr_t status, const std::string& what, const std::string& file) {
  if (status < 0) fail(what, file);
}

// Closes an HDF5 handle at scope exit.
class Handle {
 public:
  Handle(hid_t id, herr_t (*closer)(hid_t)) : id_(id), closer_(closer) {}
  ~Handle() {
    if (id_ >= 0) closer_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, -1)), closer_(other.closer_) {}
  operator hid_t() const { return id_; }

 private:
  hid_t id_;
  herr_t (*closer_)(hid_t);
};

std::vector<hsize_t> toHsize(const std::vector<std::size_t>& dims) {
  return std::vector<hsize_t>(dims.begin(), dims.end());
}

std::size_t product(const std::vector<std::size_t>& dims) {
  std::size_t n = 1;
  for (auto d : dims) n *= d;
  return n;
}

// Every dataset carries the FNV-1a hash of its bytes: HDF5 does not check values (nor, in the
// default file format, its metadata), so a flipped bit in a checkpoint would read as a valid state.
// (The later formats' metadata checksums come out wrong in the in-memory images of HDF5 1.10.)
constexpr const char* kChecksum = "mesofrac checksum";

std::uint64_t fnv1a(const void* data, std::size_t bytes) {
  std::uint64_t h = 14695981039346656037ull;
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

void writeChecksum(hid_t set, const std::string& fileName, const std::string& path, const void* data, std::size_t bytes) {
  const std::uint64_t sum = fnv1a(data, bytes);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(check(H5Acreate2(set, kChecksum, H5T_STD_U64LE, space, H5P_DEFAULT, H5P_DEFAULT), "create the checksum of " + path, fileName),
              H5Aclose);
  checkStatus(H5Awrite(attr, H5T_NATIVE_UINT64, &sum), "write the checksum of " + path, fileName);
}

// Files written before the checksums have none: they are read unchecked.
void verifyChecksum(hid_t set, const std::string& fileName, const std::string& path, const void* data, std::size_t bytes) {
  if (H5Aexists(set, kChecksum) <= 0) return;
  Handle attr(check(H5Aopen(set, kChecksum, H5P_DEFAULT), "open the checksum of " + path, fileName), H5Aclose);
  std::uint64_t stored = 0;
  checkStatus(H5Aread(attr, H5T_NATIVE_UINT64, &stored), "read the checksum of " + path, fileName);
  if (stored != fnv1a(data, bytes))
    throw Hdf5Error("the values of " + path + " in '" + fileName + "' are corrupt (their checksum does not match)");
}

void writeDataset(hid_t file, const std::string& fileName, const std::string& path, hid_t memType,
                  hid_t fileType, const void* data, const std::vector<std::size_t>& dims) {
  const auto hdims = toHsize(dims);
  Handle space(check(H5Screate_simple(static_cast<int>(hdims.size()), hdims.data(), nullptr),
                     "create a dataspace for " + path, fileName),
               H5Sclose);
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(lcpl, 1);
  Handle set(check(H5Dcreate2(file, path.c_str(), fileType, space, lcpl, H5P_DEFAULT, H5P_DEFAULT),
                   "create dataset " + path, fileName),
             H5Dclose);
  if (product(dims) > 0)
    checkStatus(H5Dwrite(set, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write dataset " + path, fileName);
  writeChecksum(set, fileName, path, data, product(dims) * H5Tget_size(memType));
}

template <class T>
std::vector<T> readDataset(hid_t file, const std::string& fileName, const std::string& path, hid_t memType,
                           std::vector<std::size_t>* dims) {
  Handle set(check(H5Dopen2(file, path.c_str(), H5P_DEFAULT), "open dataset " + path, fileName), H5Dclose);
  Handle space(check(H5Dget_space(set), "read the dataspace of " + path, fileName), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> hdims(static_cast<std::size_t>(rank > 0 ? rank : 0));
  if (rank > 0) H5Sget_simple_extent_dims(space, hdims.data(), nullptr);
  std::vector<std::size_t> d(hdims.begin(), hdims.end());
  std::vector<T> out(product(d));
  if (!out.empty())
    checkStatus(H5Dread(set, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "read dataset " + path, fileName);
  verifyChecksum(set, fileName, path, out.data(), out.size() * sizeof(T));
  if (dims) *dims = d;
  return out;
}

hid_t openObject(hid_t file, const std::string& path, const std::string& fileName) {
  return check(H5Oopen(file, path.c_str(), H5P_DEFAULT), "open object " + path, fileName);
}

void writeScalarAttribute(hid_t file, const std::string& fileName, const std::string& objectPath,
                          const std::string& name, hid_t type, const void* value) {
  Handle object(openObject(file, objectPath, fileName), H5Oclose);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  if (H5Aexists(object, name.c_str()) > 0) H5Adelete(object, name.c_str());
  Handle attr(check(H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
                    "create attribute " + objectPath + "@" + name, fileName),
              H5Aclose);
  checkStatus(H5Awrite(attr, type, value), "write attribute " + objectPath + "@" + name, fileName);
}

Handle makeStringType(std::size_t length) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, length > 0 ? length : 1);
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  H5Tset_cset(type, H5T_CSET_UTF8);
  return type;
}

}  // namespace

Hdf5File::Hdf5File(const std::string& fileName, Mode mode) : fileName_(fileName), creating_(mode == Mode::Create) {
  if (creating_) {
    // In memory (the core driver without a backing store); close() writes the image.
    Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    H5Pset_fapl_core(access, 1 << 20, 0);
    fileId_ = H5Fcreate(fileName.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access);
  } else {
    fileId_ = H5Fopen(fileName.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  }
  if (fileId_ < 0)
    throw Hdf5Error(std::string("HDF5: cannot ") + (creating_ ? "create" : "open") + " file '" + finalNameOf(fileName) + "'");
}

Hdf5File::~Hdf5File() {
  if (fileId_ >= 0) H5Fclose(static_cast<hid_t>(fileId_));  // (a file being created is discarded)
}

Hdf5File::Hdf5File(Hdf5File&& other) noexcept
    : fileName_(std::move(other.fileName_)), fileId_(std::exchange(other.fileId_, -1)), creating_(other.creating_) {}

namespace {

// Writes `bytes` to `fileName` (created or truncated); throws OutputError with the system's reason.
void writeImage(const std::string& fileName, const std::vector<char>& bytes) {
  const auto fail = [&](const char* what) {
    const int error = errno;
    throw OutputError("cannot " + std::string(what) + " '" + finalNameOf(fileName) + "': " + std::strerror(error));
  };
  const int fd = ::open(fileName.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("create");
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      const int error = errno;
      ::close(fd);
      errno = error;
      fail("write");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) fail("write");
}

}  // namespace

void Hdf5File::close() {
  if (fileId_ >= 0) {
    const auto id = static_cast<hid_t>(fileId_);
    fileId_ = -1;
    std::vector<char> image;
    if (creating_) {
      const herr_t flushed = H5Fflush(id, H5F_SCOPE_LOCAL);
      const ssize_t size = flushed < 0 ? -1 : H5Fget_file_image(id, nullptr, 0);
      if (size >= 0) image.resize(static_cast<std::size_t>(size));
      if (size < 0 || H5Fget_file_image(id, image.data(), image.size()) < 0) {
        H5Fclose(id);
        fail("build the file image", fileName_);
      }
    }
    checkStatus(H5Fclose(id), "close the file", fileName_);
    if (creating_) writeImage(fileName_, image);
  }
}

bool Hdf5File::exists(const std::string& objectPath) const {
  // Check every prefix: H5Lexists fails on a missing intermediate group.
  std::size_t pos = 0;
  while (true) {
    pos = objectPath.find('/', pos + 1);
    const std::string prefix = objectPath.substr(0, pos);
    if (!prefix.empty() && prefix != "/" && H5Lexists(static_cast<hid_t>(fileId_), prefix.c_str(), H5P_DEFAULT) <= 0)
      return false;
    if (pos == std::string::npos) return true;
  }
}

void Hdf5File::writeDoubles(const std::string& path, const double* data, const std::vector<std::size_t>& dims) {
  writeDataset(fileId_, fileName_, path, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, data, dims);
}
void Hdf5File::writeDoubles(const std::string& path, const std::vector<double>& data) {
  writeDoubles(path, data.data(), {data.size()});
}
void Hdf5File::writeInt64s(const std::string& path, const std::int64_t* data, const std::vector<std::size_t>& dims) {
  writeDataset(fileId_, fileName_, path, H5T_NATIVE_INT64, H5T_STD_I64LE, data, dims);
}
void Hdf5File::writeInt64s(const std::string& path, const std::vector<std::int64_t>& data) {
  writeInt64s(path, data.data(), {data.size()});
}

void Hdf5File::writeString(const std::string& path, const std::string& text) {
  Handle type = makeStringType(text.size());
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(lcpl, 1);
  Handle set(check(H5Dcreate2(fileId_, path.c_str(), type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT),
                   "create dataset " + path, fileName_),
             H5Dclose);
  const std::string padded = text.empty() ? std::string(1, '\0') : text;
  checkStatus(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, padded.data()), "write dataset " + path, fileName_);
  writeChecksum(set, fileName_, path, text.data(), text.size());
}

void Hdf5File::writeAttribute(const std::string& objectPath, const std::string& name, const std::string& value) {
  Handle type = makeStringType(value.size());
  const std::string padded = value.empty() ? std::string(1, '\0') : value;
  writeScalarAttribute(fileId_, fileName_, objectPath, name, type, padded.data());
}
void Hdf5File::writeAttribute(const std::string& objectPath, const std::string& name, double value) {
  writeScalarAttribute(fileId_, fileName_, objectPath, name, H5T_NATIVE_DOUBLE, &value);
}
void Hdf5File::writeAttribute(const std::string& objectPath, const std::string& name, std::int64_t value) {
  writeScalarAttribute(fileId_, fileName_, objectPath, name, H5T_NATIVE_INT64, &value);
}

std::vector<double> Hdf5File::readDoubles(const std::string& path, std::vector<std::size_t>* dims) const {
  return readDataset<double>(fileId_, fileName_, path, H5T_NATIVE_DOUBLE, dims);
}
std::vector<std::int64_t> Hdf5File::readInt64s(const std::string& path, std::vector<std::size_t>* dims) const {
  return readDataset<std::int64_t>(fileId_, fileName_, path, H5T_NATIVE_INT64, dims);
}

std::string Hdf5File::readString(const std::string& path) const {
  Handle set(check(H5Dopen2(fileId_, path.c_str(), H5P_DEFAULT), "open dataset " + path, fileName_), H5Dclose);
  Handle type(H5Dget_type(set), H5Tclose);
  const std::size_t size = H5Tget_size(type);
  std::string text(size, '\0');
  Handle memType = makeStringType(size);
  checkStatus(H5Dread(set, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()), "read dataset " + path, fileName_);
  text.resize(text.find_last_not_of('\0') + 1);
  verifyChecksum(set, fileName_, path, text.data(), text.size());
  return text;
}

std::string Hdf5File::readStringAttribute(const std::string& objectPath, const std::string& name) const {
  Handle object(openObject(fileId_, objectPath, fileName_), H5Oclose);
  Handle attr(check(H5Aopen(object, name.c_str(), H5P_DEFAULT), "open attribute " + objectPath + "@" + name, fileName_),
              H5Aclose);
  Handle type(H5Aget_type(attr), H5Tclose);
  const std::size_t size = H5Tget_size(type);
  std::string text(size, '\0');
  Handle memType = makeStringType(size);
  checkStatus(H5Aread(attr, memType, text.data()), "read attribute " + objectPath + "@" + name, fileName_);
  text.resize(text.find_last_not_of('\0') + 1);
  return text;
}

bool Hdf5File::hasAttribute(const std::string& objectPath, const std::string& name) const {
  Handle object(openObject(fileId_, objectPath, fileName_), H5Oclose);
  return check(H5Aexists(object, name.c_str()), "look for attribute " + objectPath + "@" + name, fileName_) > 0;
}

double Hdf5File::readDoubleAttribute(const std::string& objectPath, const std::string& name) const {
  Handle object(openObject(fileId_, objectPath, fileName_), H5Oclose);
  Handle attr(check(H5Aopen(object, name.c_str(), H5P_DEFAULT), "open attribute " + objectPath + "@" + name, fileName_),
              H5Aclose);
  double value = 0;
  checkStatus(H5Aread(attr, H5T_NATIVE_DOUBLE, &value), "read attribute " + objectPath + "@" + name, fileName_);
  return value;
}

std::int64_t Hdf5File::readInt64Attribute(const std::string& objectPath, const std::string& name) const {
  Handle object(openObject(fileId_, objectPath, fileName_), H5Oclose);
  Handle attr(check(H5Aopen(object, name.c_str(), H5P_DEFAULT), "open attribute " + objectPath + "@" + name, fileName_),
              H5Aclose);
  std::int64_t value = 0;
  checkStatus(H5Aread(attr, H5T_NATIVE_INT64, &value), "read attribute " + objectPath + "@" + name, fileName_);
  return value;
}

}  // namespace mesofrac::io
