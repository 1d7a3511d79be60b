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

  // Row-major datasets: `columns` = 1 for a series, 3 for vectors.
  void write(const std::string& name, const std::vector<double>& values, std::size_t columns = 1,
             const std::string& units = "") const;
  void write(const std::string& name, const std::vector<std::int64_t>& values, std::size_t columns = 1) const;
  std::vector<double> read_doubles(const std::string& name) const;
  std::vector<std::int64_t> read_integers(const std::string& name) const;

  void attribute(const std::string& name, const std::string& value) const;
  void attribute(const std::string& name, double value) const;
  void attribute(const std::string& name, std::int64_t value) const;
  std::string string_attribute(const std::string& name) const;
  double double_attribute(const std::string& name) const;

 protected:
  hid_t id_;
  std::string file_;
  std::string path_;
};

class File : public Group {
 public:
  static File create(const std::filesystem::path& path);  // new: fails if anything is there
  static File open(const std::filesystem::path& path);    // read-only
  void flush() const;
  void close();  // throws when the data cannot reach the disk; the destructor closes silently
  File(File&&) = default;

 private:
  using Group::Group;
};

}  // namespace pendular::store
