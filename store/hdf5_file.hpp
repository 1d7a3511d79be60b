#pragma once
// A small RAII layer over the HDF5 C API: what the results store needs and no more. Every failure
// throws with the file and the object named.
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace pendular::store {

class Hdf5Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A file that opens but is not as pendular wrote it: no content digest, or one that no longer
// matches (an edited dataset or attribute, a flipped bit). Its reader sets it aside and redoes it.
class IntegrityError : public Hdf5Error {
 public:
  using Hdf5Error::Hdf5Error;
};

// A file of another result layout than this pendular's (its names, shapes or meanings differ): read
// as one that fails its integrity check, so a run sets it aside and redoes it and validate refuses it.
class LayoutError : public IntegrityError {
 public:
  using IntegrityError::IntegrityError;
};

// The result layout every file carries as its root attribute "layout_version" (written by close()).
// Raised whenever a dataset, attribute or group of any file kind is renamed, removed, reshaped or
// changes meaning (CHANGELOG.md lists each); files from before the attribute existed are layout 1.
// 2: the shear summary and the checkpoint's loop state as named attributes (were positional arrays).
inline constexpr std::int64_t layout_version = 2;

// A group (or the file's root) that datasets and attributes are written into and read from.
class Group {
 public:
  Group(hid_t id, std::string file, std::string path) : id_(id), file_(std::move(file)), path_(std::move(path)) {}
  Group(const Group&) = delete;
  Group& operator=(const Group&) = delete;
  Group(Group&& other) noexcept;
  ~Group();

  Group create_group(const std::string& name) const;
  Group open_group(const std::string& name) const;
  bool has(const std::string& name) const;
  bool has_attribute(const std::string& name) const;
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }  // "" for the file's root

  // Row-major datasets: `columns` = 1 for a series (rank 1), 3 for vectors (rank 2, N x 3).
  void write(const std::string& name, const std::vector<double>& values, std::size_t columns = 1,
             const std::string& units = "") const;
  void write(const std::string& name, const std::vector<std::int64_t>& values, std::size_t columns = 1) const;
  // Read as written: floating-point (integer) values, the rank and column count `columns` implies, a
  // size the file can hold; anything else is an IntegrityError naming the file and the dataset.
  std::vector<double> read_doubles(const std::string& name, std::size_t columns = 1) const;
  std::vector<std::int64_t> read_integers(const std::string& name, std::size_t columns = 1) const;
  // A dataset's row count, its shape checked as the readers check it (nothing read but the shape).
  std::size_t rows(const std::string& name, std::size_t columns = 1) const;

  void attribute(const std::string& name, const std::string& value) const;
  void attribute(const std::string& name, double value) const;
  void attribute(const std::string& name, std::int64_t value) const;
  // One value (a scalar or one-element dataspace) of the reader's class, else an IntegrityError
  // naming the file and the attribute: a fixed-length string; a number (floating-point, or an integer
  // such as a count); an integer.
  std::string string_attribute(const std::string& name) const;
  double double_attribute(const std::string& name) const;
  std::int64_t integer_attribute(const std::string& name) const;

 protected:
  hid_t id_;
  std::string file_;
  std::string path_;
};

// Every file pendular writes carries a digest of its whole content (each dataset's and attribute's
// name, datatype, shape and stored bytes, in name order) as the root attribute "content_digest",
// written by close(); open() accepts a regular file only (no FIFO, device or symbolic link), then
// recomputes the digest and throws IntegrityError when it is missing, of another scheme, or differs.
class File : public Group {
 public:
  static File create(const std::filesystem::path& path);  // new: fails if anything is there
  static File open(const std::filesystem::path& path);    // read-only, digest verified
  void flush() const;
  // Seals (writes the content digest) and closes; throws when the data cannot reach the disk. The
  // destructor closes silently without sealing: such a file will not open.
  void close();
  File(File&&) = default;

 private:
  File(hid_t id, std::string file, std::string path, bool writable)
      : Group(id, std::move(file), std::move(path)), writable_(writable) {}
  bool writable_ = false;
};

// The content digest of an open file (what close() records), e.g. "fnv1a64v2:0123456789abcdef". It
// refuses (IntegrityError) soft and external links, datatypes pendular never writes, and sizes larger
// than the file. What it does not defend against: hdf5_file.cpp, at its Digest.
std::string content_digest(hid_t file);

}  // namespace pendular::store
