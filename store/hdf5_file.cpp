#include "store/hdf5_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <set>
#include <utility>

namespace pendular::store {

namespace {
// Silences HDF5's own stack printout: errors are reported once, by us, with context.
// (HDF5 keeps that setting per thread, so every entry point below repeats it for its thread.) And
// no atexit clean-up: after a failed close (a full disk) HDF5's own exit handler retries the close
// and crashes; every file is closed explicitly here instead.
void quiet_errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
struct QuietErrors {
  QuietErrors() {
    H5dont_atexit();
    quiet_errors();
  }
} const quiet;

hid_t check(hid_t id, const std::string& what) {
  if (id < 0) throw Hdf5Error("HDF5: " + what);
  return id;
}
void check_status(herr_t status, const std::string& what) {
  if (status < 0) throw Hdf5Error("HDF5: " + what);
}

struct Handle {  // closes any HDF5 object id
  hid_t id;
  herr_t (*close)(hid_t);
  Handle(hid_t object, herr_t (*closer)(hid_t)) : id(object), close(closer) {}
  Handle(Handle&& other) noexcept : id(std::exchange(other.id, -1)), close(other.close) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle& operator=(Handle&&) = delete;
  ~Handle() {
    if (id >= 0) close(id);
  }
};
}  // namespace

Group::Group(Group&& other) noexcept : id_(other.id_), file_(std::move(other.file_)), path_(std::move(other.path_)) {
  other.id_ = -1;
}

Group::~Group() {
  if (id_ < 0) return;
  if (H5Iget_type(id_) == H5I_FILE)
    H5Fclose(id_);
  else
    H5Gclose(id_);
}

Group Group::create_group(const std::string& name) const {
  const hid_t id = check(H5Gcreate2(id_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                         "cannot create group " + path_ + "/" + name + " in " + file_);
  return Group(id, file_, path_ + "/" + name);
}

Group Group::open_group(const std::string& name) const {
  const hid_t id = check(H5Gopen2(id_, name.c_str(), H5P_DEFAULT), "no group " + path_ + "/" + name + " in " + file_);
  return Group(id, file_, path_ + "/" + name);
}

bool Group::has(const std::string& name) const { return H5Lexists(id_, name.c_str(), H5P_DEFAULT) > 0; }
bool Group::has_attribute(const std::string& name) const { return H5Aexists(id_, name.c_str()) > 0; }

namespace {
void write_string_attribute(hid_t owner, const std::string& file, const std::string& path, const std::string& name,
                            const std::string& value) {
  Handle type{check(H5Tcopy(H5T_C_S1), "string type"), H5Tclose};
  check_status(H5Tset_size(type.id, std::max<std::size_t>(1, value.size())), "string size");
  Handle space{check(H5Screate(H5S_SCALAR), "scalar space"), H5Sclose};
  Handle attr{check(H5Acreate2(owner, name.c_str(), type.id, space.id, H5P_DEFAULT, H5P_DEFAULT),
                    "cannot create attribute " + name + " on " + path + " in " + file),
              H5Aclose};
  const std::string padded = value.empty() ? std::string(1, '\0') : value;
  check_status(H5Awrite(attr.id, type.id, padded.data()), "cannot write attribute " + name + " in " + file);
}

template <class T>
void write_array(hid_t where, const std::string& file, const std::string& path, const std::string& name,
                 const std::vector<T>& values, std::size_t columns, hid_t type) {
  const hsize_t dims[2] = {columns ? values.size() / columns : 0, columns};
  Handle space{check(H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr), "dataspace"), H5Sclose};
  Handle set{check(H5Dcreate2(where, name.c_str(), type, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                   "cannot create dataset " + path + "/" + name + " in " + file),
             H5Dclose};
  if (!values.empty())
    check_status(H5Dwrite(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
                 "cannot write dataset " + path + "/" + name + " in " + file + " (disk full?)");
}

// The most bytes an object of `file` can hold: its file's size. pendular writes datasets contiguous and
// uncompressed, so a declared size above it is a lie; checked before anything is allocated.
hsize_t bytes_in_file(hid_t object) {
  Handle file{H5Iget_file_id(object), H5Fclose};
  hsize_t size = 0;
  if (file.id < 0 || H5Fget_filesize(file.id, &size) < 0) throw Hdf5Error("HDF5: cannot tell a file's size");
  return size;
}

const char* class_name(H5T_class_t type_class) {
  switch (type_class) {
    case H5T_INTEGER:
      return "integer";
    case H5T_FLOAT:
      return "floating-point";
    case H5T_STRING:
      return "string";
    default:
      return "other";
  }
}

// The value count of a dataspace, refused when its storage could not fit in the file.
std::size_t bounded_count(hid_t space, std::size_t value_size, hsize_t limit, const std::string& what) {
  const hssize_t count = H5Sget_simple_extent_npoints(space);
  if (count < 0) throw IntegrityError(what + " has an unreadable dataspace");
  const auto values = static_cast<hsize_t>(count);
  if (value_size != 0 && values > limit / value_size)
    throw IntegrityError(what + " declares " + std::to_string(values) + " values of " + std::to_string(value_size) +
                         " bytes, more than the file's " + std::to_string(limit) + " bytes hold");
  return static_cast<std::size_t>(values);
}

// A dataset's shape as pendular writes it: `columns` = 1 a series (rank 1), another count a table of
// that many columns (rank 2); its rows, after its size is bounded by the file's.
std::size_t checked_rows(hid_t set, hid_t type, const std::string& what, std::size_t columns, std::size_t value_size) {
  Handle space{check(H5Dget_space(set), "dataspace"), H5Sclose};
  const int rank = H5Sget_simple_extent_ndims(space.id);
  const int expected_rank = columns == 1 ? 1 : 2;
  if (rank != expected_rank || H5Sget_simple_extent_type(space.id) != H5S_SIMPLE)
    throw IntegrityError(what + " has rank " + std::to_string(rank) + ", not " + std::to_string(expected_rank));
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space.id, dims, nullptr);
  if (rank == 2 && dims[1] != columns)
    throw IntegrityError(what + " has " + std::to_string(dims[1]) + " columns, not " + std::to_string(columns));
  bounded_count(space.id, std::max(H5Tget_size(type), value_size), bytes_in_file(set), what);
  return static_cast<std::size_t>(dims[0]);
}

template <class T>
std::vector<T> read_array(hid_t where, const std::string& file, const std::string& path, const std::string& name,
                          H5T_class_t type_class, hid_t memory_type, std::size_t columns) {
  const std::string what = file + ": dataset " + path + "/" + name;
  Handle set{check(H5Dopen2(where, name.c_str(), H5P_DEFAULT), "no dataset " + path + "/" + name + " in " + file),
             H5Dclose};
  Handle type{check(H5Dget_type(set.id), "dataset type"), H5Tclose};
  if (H5Tget_class(type.id) != type_class)
    throw IntegrityError(what + " holds " + class_name(H5Tget_class(type.id)) + " values, not " +
                         class_name(type_class) + " ones");
  const std::size_t rows = checked_rows(set.id, type.id, what, columns, sizeof(T));
  std::vector<T> values(rows * columns);
  if (!values.empty())
    check_status(H5Dread(set.id, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
                 "cannot read dataset " + path + "/" + name + " in " + file);
  return values;
}
}  // namespace

void Group::write(const std::string& name, const std::vector<double>& values, std::size_t columns,
                  const std::string& units) const {
  write_array(id_, file_, path_, name, values, columns, H5T_NATIVE_DOUBLE);
  if (units.empty()) return;
  Handle set{check(H5Dopen2(id_, name.c_str(), H5P_DEFAULT), "cannot reopen " + path_ + "/" + name), H5Dclose};
  write_string_attribute(set.id, file_, path_ + "/" + name, "units", units);
}

void Group::write(const std::string& name, const std::vector<std::int64_t>& values, std::size_t columns) const {
  write_array(id_, file_, path_, name, values, columns, H5T_NATIVE_INT64);
}

std::vector<double> Group::read_doubles(const std::string& name, std::size_t columns) const {
  return read_array<double>(id_, file_, path_, name, H5T_FLOAT, H5T_NATIVE_DOUBLE, columns);
}

std::vector<std::int64_t> Group::read_integers(const std::string& name, std::size_t columns) const {
  return read_array<std::int64_t>(id_, file_, path_, name, H5T_INTEGER, H5T_NATIVE_INT64, columns);
}

std::size_t Group::rows(const std::string& name, std::size_t columns) const {
  Handle set{check(H5Dopen2(id_, name.c_str(), H5P_DEFAULT), "no dataset " + path_ + "/" + name + " in " + file_),
             H5Dclose};
  Handle type{check(H5Dget_type(set.id), "dataset type"), H5Tclose};
  return checked_rows(set.id, type.id, file_ + ": dataset " + path_ + "/" + name, columns, 1);
}

void Group::attribute(const std::string& name, const std::string& value) const {
  write_string_attribute(id_, file_, path_, name, value);
}

void Group::attribute(const std::string& name, double value) const {
  Handle space{check(H5Screate(H5S_SCALAR), "scalar space"), H5Sclose};
  Handle attr{check(H5Acreate2(id_, name.c_str(), H5T_NATIVE_DOUBLE, space.id, H5P_DEFAULT, H5P_DEFAULT),
                    "cannot create attribute " + name + " on " + path_ + " in " + file_),
              H5Aclose};
  check_status(H5Awrite(attr.id, H5T_NATIVE_DOUBLE, &value), "cannot write attribute " + name + " in " + file_);
}

void Group::attribute(const std::string& name, std::int64_t value) const {
  Handle space{check(H5Screate(H5S_SCALAR), "scalar space"), H5Sclose};
  Handle attr{check(H5Acreate2(id_, name.c_str(), H5T_NATIVE_INT64, space.id, H5P_DEFAULT, H5P_DEFAULT),
                    "cannot create attribute " + name + " on " + path_ + " in " + file_),
              H5Aclose};
  check_status(H5Awrite(attr.id, H5T_NATIVE_INT64, &value), "cannot write attribute " + name + " in " + file_);
}

namespace {
// An attribute holding one value (a scalar or one-element dataspace) of one of the accepted classes;
// anything else is refused before a byte is read, so a value never lands in a buffer of another size.
struct SingleAttribute {
  Handle attr;
  Handle type;
};
SingleAttribute open_single(hid_t owner, const std::string& file, const std::string& path, const std::string& name,
                            std::initializer_list<H5T_class_t> accepted) {
  const std::string what = file + ": attribute " + (path.empty() ? "/" : path) + "@" + name;
  Handle attr{check(H5Aopen(owner, name.c_str(), H5P_DEFAULT), "no attribute " + name + " on " + path + " in " + file),
              H5Aclose};
  Handle type{check(H5Aget_type(attr.id), "attribute type"), H5Tclose};
  const H5T_class_t type_class = H5Tget_class(type.id);
  if (std::find(accepted.begin(), accepted.end(), type_class) == accepted.end())
    throw IntegrityError(what + " holds " + class_name(type_class) + " values, not " + class_name(*accepted.begin()) +
                         " ones");
  Handle space{check(H5Aget_space(attr.id), "attribute space"), H5Sclose};
  const int rank = H5Sget_simple_extent_ndims(space.id);
  const hssize_t count = H5Sget_simple_extent_npoints(space.id);
  if (rank < 0 || count != 1)  // a 1 x 1 array is one value too
    throw IntegrityError(what + " is not one value (rank " + std::to_string(rank) + ", " + std::to_string(count) +
                         " values)");
  return {std::move(attr), std::move(type)};
}
}  // namespace

std::string Group::string_attribute(const std::string& name) const {
  const SingleAttribute a = open_single(id_, file_, path_, name, {H5T_STRING});
  const std::string what = file_ + ": attribute " + (path_.empty() ? "/" : path_) + "@" + name;
  if (H5Tis_variable_str(a.type.id) != 0) throw IntegrityError(what + " is a variable-length string");
  const std::size_t size = H5Tget_size(a.type.id);
  if (size > bytes_in_file(a.attr.id)) throw IntegrityError(what + " declares more bytes than its file holds");
  std::string value(size, '\0');
  check_status(H5Aread(a.attr.id, a.type.id, value.data()), "cannot read attribute " + name + " in " + file_);
  while (!value.empty() && value.back() == '\0') value.pop_back();
  return value;
}

double Group::double_attribute(const std::string& name) const {
  // Counts (grains, steps) are written as integers and read as numbers too; HDF5 converts exactly.
  const SingleAttribute a = open_single(id_, file_, path_, name, {H5T_FLOAT, H5T_INTEGER});
  double value = 0;
  check_status(H5Aread(a.attr.id, H5T_NATIVE_DOUBLE, &value), "cannot read attribute " + name + " in " + file_);
  return value;
}

std::int64_t Group::integer_attribute(const std::string& name) const {
  const SingleAttribute a = open_single(id_, file_, path_, name, {H5T_INTEGER});
  std::int64_t value = 0;
  check_status(H5Aread(a.attr.id, H5T_NATIVE_INT64, &value), "cannot read attribute " + name + " in " + file_);
  return value;
}

namespace {
constexpr const char* digest_attribute = "content_digest";
constexpr const char* layout_attribute = "layout_version";
// The digest's scheme, written before its value: a file sealed under another scheme is set aside.
constexpr const char* digest_scheme = "fnv1a64v2:";

// FNV-1a, 64 bits, over what a reader reads: each object's path, datatype (class, size, byte order,
// sign, precision and float fields), dataspace (kind, rank, dims) and stored bytes, every variable
// part preceded by its length. An edit, a flipped bit or a re-declared type or shape changes it.
// It does not defend against a forger, who can recompute it or engineer a collision (64 bits, not
// a cryptographic hash; the files are the user's own), nor cover what no reader reads (storage
// layout, chunking, filters, fill values, free space, object header order), nor judge values: a
// NaN or a negative radius, sealed, is the readers' and the engine's to refuse.
struct Digest {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void add(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < size; ++k) h = (h ^ bytes[k]) * 0x100000001b3ull;
  }
  void number(std::uint64_t value) { add(&value, sizeof value); }
  void bytes(const void* data, std::size_t size) {
    number(size);
    add(data, size);
  }
  void add(const std::string& text) { bytes(text.data(), text.size()); }
};

struct Link {
  std::string name;
  H5L_type_t type;
};

std::vector<std::string> attribute_names(hid_t object) {
  std::vector<std::string> names;
  hsize_t index = 0;
  const auto collect = [](hid_t, const char* name, const H5A_info_t*, void* out) -> herr_t {
    static_cast<std::vector<std::string>*>(out)->emplace_back(name);
    return 0;
  };
  check_status(H5Aiterate2(object, H5_INDEX_NAME, H5_ITER_INC, &index, collect, &names), "cannot list attributes");
  return names;
}

std::vector<Link> links_in_order(hid_t group) {
  std::vector<Link> links;
  hsize_t index = 0;
  const auto collect = [](hid_t, const char* name, const H5L_info_t* info, void* out) -> herr_t {
    static_cast<std::vector<Link>*>(out)->push_back({name, info->type});
    return 0;
  };
  check_status(H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, &index, collect, &links), "cannot list a group");
  return links;
}

// Only the classes pendular writes (integers, floats, fixed-length strings) are read through: any
// other (variable-length, compound, reference, ...) would be read as pointers or not at all.
void add_type(Digest& digest, hid_t type, const std::string& what) {
  const H5T_class_t type_class = H5Tget_class(type);
  if (type_class != H5T_INTEGER && type_class != H5T_FLOAT && type_class != H5T_STRING)
    throw IntegrityError(what + " has a datatype of a class pendular never writes");
  if (type_class == H5T_STRING && H5Tis_variable_str(type) != 0)
    throw IntegrityError(what + " is a variable-length string, which pendular never writes");
  digest.number(static_cast<std::uint64_t>(type_class));
  digest.number(H5Tget_size(type));
  if (type_class == H5T_STRING) {
    digest.number(static_cast<std::uint64_t>(H5Tget_cset(type)));
    digest.number(static_cast<std::uint64_t>(H5Tget_strpad(type)));
    return;
  }
  digest.number(static_cast<std::uint64_t>(H5Tget_order(type)));
  digest.number(H5Tget_precision(type));
  digest.number(static_cast<std::uint64_t>(H5Tget_offset(type)));
  if (type_class == H5T_INTEGER) {
    digest.number(static_cast<std::uint64_t>(H5Tget_sign(type)));
    return;
  }
  std::size_t fields[5] = {0, 0, 0, 0, 0};
  check_status(H5Tget_fields(type, &fields[0], &fields[1], &fields[2], &fields[3], &fields[4]), "float fields");
  for (const std::size_t f : fields) digest.number(f);
  digest.number(H5Tget_ebias(type));
  digest.number(static_cast<std::uint64_t>(H5Tget_norm(type)));
}

// The dataspace's kind, rank and dims; its value count, bounded by the file's size before any read.
std::size_t add_space(Digest& digest, hid_t space, std::size_t value_size, hsize_t limit, const std::string& what) {
  const H5S_class_t kind = H5Sget_simple_extent_type(space);
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 0 || rank > H5S_MAX_RANK) throw IntegrityError(what + " has an unreadable dataspace");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  digest.number(static_cast<std::uint64_t>(kind));
  digest.number(static_cast<std::uint64_t>(rank));
  for (const hsize_t d : dims) digest.number(d);
  return bounded_count(space, value_size, limit, what);
}

// The stored bytes of an attribute or dataset, read in its file type (no conversion).
void add_attributes(Digest& digest, hid_t object, const std::string& path, bool skip_digest, hsize_t limit) {
  for (const auto& name : attribute_names(object)) {
    if (skip_digest && name == digest_attribute) continue;
    const std::string what = "attribute " + path + "@" + name;
    Handle attr{check(H5Aopen(object, name.c_str(), H5P_DEFAULT), "cannot open " + what), H5Aclose};
    Handle type{check(H5Aget_type(attr.id), "attribute type"), H5Tclose};
    Handle space{check(H5Aget_space(attr.id), "attribute space"), H5Sclose};
    digest.add(what);
    add_type(digest, type.id, what);
    const std::size_t size = H5Tget_size(type.id);
    std::vector<unsigned char> bytes(add_space(digest, space.id, size, limit, what) * size);
    if (!bytes.empty()) check_status(H5Aread(attr.id, type.id, bytes.data()), "cannot read " + what);
    digest.bytes(bytes.data(), bytes.size());
  }
}

// Objects already hashed, by file and address: a hard link back to a parent group is legal HDF5.
using Visited = std::set<std::pair<unsigned long, haddr_t>>;

// pendular nests groups three deep (snapshots/NNN); a walk far deeper would exhaust the stack.
constexpr int deepest_group = 16;

void add_group(Digest& digest, hid_t group, const std::string& path, hsize_t limit, Visited& visited, int depth) {
  if (depth > deepest_group)
    throw IntegrityError(path + " is nested deeper than " + std::to_string(deepest_group) + " groups");
  add_attributes(digest, group, path, path == "/", limit);
  for (const auto& link : links_in_order(group)) {
    const std::string child = (path == "/" ? "/" : path + "/") + link.name;
    // Soft and external links lead outside the walk (another file, a FIFO, a loop); pendular writes none.
    if (link.type != H5L_TYPE_HARD) throw IntegrityError(child + " is a soft or external link");
    Handle object{check(H5Oopen(group, link.name.c_str(), H5P_DEFAULT), "cannot open " + child), H5Oclose};
    H5O_info_t info;
    check_status(H5Oget_info2(object.id, &info, H5O_INFO_BASIC), "cannot inspect " + child);
    if (!visited.insert({info.fileno, info.addr}).second) {
      digest.add("seen again " + child);
      continue;
    }
    const H5I_type_t kind = H5Iget_type(object.id);
    if (kind == H5I_GROUP) {
      digest.add("group " + child);
      add_group(digest, object.id, child, limit, visited, depth + 1);
      continue;
    }
    if (kind != H5I_DATASET) throw IntegrityError(child + " is neither a group nor a dataset");
    Handle type{check(H5Dget_type(object.id), "dataset type"), H5Tclose};
    Handle space{check(H5Dget_space(object.id), "dataspace"), H5Sclose};
    const std::string what = "dataset " + child;
    digest.add(what);
    add_type(digest, type.id, what);
    const std::size_t size = H5Tget_size(type.id);
    std::vector<unsigned char> bytes(add_space(digest, space.id, size, limit, what) * size);
    if (!bytes.empty())
      check_status(H5Dread(object.id, type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()), "cannot read " + child);
    digest.bytes(bytes.data(), bytes.size());
    add_attributes(digest, object.id, child, false, limit);
  }
}

// A result file is a regular file: a FIFO, device or directory in its place would block H5Fopen (a
// FIFO until a writer comes) or read as garbage, and a symbolic link may point anywhere. Opened
// without blocking or following, then checked; the identity returned is compared after H5Fopen.
std::pair<dev_t, ino_t> regular_file_identity(const std::filesystem::path& path) {
  const int descriptor = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOFOLLOW | O_CLOEXEC);
  if (descriptor < 0) {
    if (errno == ELOOP) throw IntegrityError(path.string() + " is a symbolic link, not a regular file");
    throw Hdf5Error("cannot open " + path.string() + ": " + std::strerror(errno));
  }
  struct stat status {};
  const int stat_result = ::fstat(descriptor, &status);
  ::close(descriptor);
  if (stat_result != 0) throw Hdf5Error("cannot open " + path.string() + ": " + std::strerror(errno));
  if (!S_ISREG(status.st_mode))
    throw IntegrityError(path.string() + " is not a regular file (a FIFO, device, socket or directory)");
  return {status.st_dev, status.st_ino};
}

// The identity of the file HDF5 opened (its sec2 driver's descriptor), to catch a swap after the check.
std::pair<dev_t, ino_t> opened_identity(hid_t file, const std::string& name) {
  void* handle = nullptr;
  struct stat status {};
  if (H5Fget_vfd_handle(file, H5P_DEFAULT, &handle) < 0 || handle == nullptr ||
      ::fstat(*static_cast<int*>(handle), &status) != 0)
    throw Hdf5Error("cannot tell which file " + name + " opened");
  return {status.st_dev, status.st_ino};
}
}  // namespace

std::string content_digest(hid_t file) {
  Digest digest;
  Visited visited;
  H5O_info_t root;
  check_status(H5Oget_info_by_name2(file, "/", &root, H5O_INFO_BASIC, H5P_DEFAULT), "cannot inspect the root group");
  visited.insert({root.fileno, root.addr});  // a link back to it is seen again, never walked a second time
  add_group(digest, file, "/", bytes_in_file(file), visited, 0);
  char text[40];
  std::snprintf(text, sizeof text, "%s%016llx", digest_scheme, static_cast<unsigned long long>(digest.h));
  return text;
}

File File::create(const std::filesystem::path& path) {
  quiet_errors();
  // Exclusive: a file (or a link) already there is an error, so nothing is written through a link.
  const hid_t id = check(H5Fcreate(path.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, H5P_DEFAULT),
                         "cannot create " + path.string() + " (is the directory writable, and the name free?)");
  return File(id, path.string(), "", true);
}

File File::open(const std::filesystem::path& path) {
  quiet_errors();
  const auto identity = regular_file_identity(path);
  const hid_t id = check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "cannot open " + path.string());
  File file(id, path.string(), "", false);
  if (opened_identity(id, path.string()) != identity)
    throw IntegrityError(path.string() + " was replaced while it was being opened");
  if (!file.has_attribute(digest_attribute))
    throw IntegrityError(path.string() + " has no content digest: not written whole by this version of pendular");
  const std::string stored = file.string_attribute(digest_attribute);
  if (stored.rfind(digest_scheme, 0) != 0)
    throw IntegrityError(path.string() + " is sealed with another content digest scheme (" +
                         stored.substr(0, stored.find(':') + 1) + ", this pendular's " + digest_scheme +
                         "): run it again (CHANGELOG.md says what changed)");
  std::string now;
  try {
    now = content_digest(id);
  } catch (const Hdf5Error& e) {
    throw IntegrityError(path.string() + " cannot be read through: " + e.what());
  }
  if (stored != now)
    throw IntegrityError(path.string() + " has changed since pendular wrote it (content digest " + now + ", recorded " +
                         stored + ")");
  if (!file.has_attribute(layout_attribute))
    throw LayoutError(path.string() +
                      " was written before result layouts were numbered (layout 1); this pendular reads"
                      " layout " +
                      std::to_string(layout_version) + ": run it again (CHANGELOG.md says what changed)");
  const std::int64_t layout = file.integer_attribute(layout_attribute);
  if (layout != layout_version)
    throw LayoutError(path.string() + " has result layout " + std::to_string(layout) + "; this pendular reads layout " +
                      std::to_string(layout_version) +
                      ": run it again with this pendular, or read it with the one that"
                      " wrote it (its pendular_git_revision attribute)");
  return file;
}

void File::flush() const { check_status(H5Fflush(id_, H5F_SCOPE_GLOBAL), "cannot write " + file_ + " (disk full?)"); }

void File::close() {
  if (id_ < 0) return;
  if (writable_) {
    writable_ = false;
    attribute(layout_attribute, layout_version);  // before the digest, which covers it
    attribute(digest_attribute, content_digest(id_));
  }
  const hid_t id = id_;
  id_ = -1;  // a failed close is not retried by the destructor
  check_status(H5Fclose(id), "cannot write " + file_ + " (disk full?)");
}

}  // namespace pendular::store
