#include "io/hdf5_file.hpp"

#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace drumroll::io {

void init_hdf5() {
  static std::once_flag once;
  std::call_once(once, [] {
    H5dont_atexit();  // must come before the library starts, hence first
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  });
}

namespace {
// The reason HDF5 gives for the failure just reported, most specific first: the operating
// system's error where a file driver recorded one ("errno = 28" in its message), else the
// innermost description. Clears the error stack.
std::string error_reason() {
  struct Found {
    std::string os, innermost;
  } found;
  const auto visit = [](unsigned, const H5E_error2_t* e, void* data) -> herr_t {
    auto& f = *static_cast<Found*>(data);
    const char* desc = e->desc ? e->desc : "";
    if (f.innermost.empty()) f.innermost = desc;
    if (f.os.empty()) {
      if (const char* at = std::strstr(desc, "errno = ")) {
        const int err = std::atoi(at + 8);
        if (err > 0) f.os = std::strerror(err);
      }
    }
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, visit, &found);
  H5Eclear2(H5E_DEFAULT);
  return !found.os.empty() ? found.os : found.innermost;
}
[[noreturn]] void fail(const std::string& what) {
  const std::string why = error_reason();
  throw std::runtime_error("HDF5: " + what + " failed" + (why.empty() ? "" : ": " + why));
}
void check(herr_t status, const std::string& what) {
  if (status < 0) fail(what);
}
hid_t checked(hid_t id, const std::string& what) {
  if (id < 0) fail(what);
  return id;
}
}  // namespace

H5Handle& H5Handle::operator=(H5Handle&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_, closer_ = o.closer_;
    o.id_ = -1;
  }
  return *this;
}

void H5Handle::reset() {
  if (id_ >= 0 && closer_ && closer_(id_) < 0) H5Eclear2(H5E_DEFAULT);
  id_ = -1;
}

void H5Handle::close(const std::string& what) {
  if (id_ < 0 || !closer_) return;
  const herr_t status = closer_(id_);
  id_ = -1;  // a failed close is not retried: the handle is given up either way
  check(status, what);
}

H5Handle create_file(const std::string& path) {
  init_hdf5();
  return {checked(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), "create " + path), H5Fclose};
}

H5Handle open_file(const std::string& path, bool writable) {
  init_hdf5();
  H5Handle h(H5Fopen(path.c_str(), writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!h.valid()) {
    const std::string why = error_reason();
    throw std::runtime_error(path + ": not a readable HDF5 file" + (why.empty() ? "" : " (" + why + ")"));
  }
  return h;
}

void flush_file(hid_t file, const std::string& what) { check(H5Fflush(file, H5F_SCOPE_GLOBAL), what); }

H5Handle create_group(hid_t loc, const std::string& name) {
  return {checked(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create group " + name), H5Gclose};
}

H5Handle open_group(hid_t loc, const std::string& name) {
  return {checked(H5Gopen2(loc, name.c_str(), H5P_DEFAULT), "open group " + name), H5Gclose};
}

bool exists(hid_t loc, const std::string& path) {
  // Checks each level, as H5Lexists requires.
  std::size_t pos = 0;
  while (true) {
    pos = path.find('/', pos + 1);
    const std::string part = path.substr(0, pos);
    if (!part.empty() && part != "/" && H5Lexists(loc, part.c_str(), H5P_DEFAULT) <= 0) return false;
    if (pos == std::string::npos) return true;
  }
}

void write_matrix(hid_t loc, const std::string& name, const double* data, std::size_t rows,
                  std::size_t cols) {
  const hsize_t dims[2] = {rows, cols};
  H5Handle space(checked(H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr), "dataspace"), H5Sclose);
  H5Handle ds(checked(H5Dcreate2(loc, name.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT,
                                 H5P_DEFAULT, H5P_DEFAULT), "create dataset " + name), H5Dclose);
  if (rows * cols > 0) check(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write " + name);
}

void write_ints(hid_t loc, const std::string& name, const std::vector<long long>& data) {
  const hsize_t dims[1] = {data.size()};
  H5Handle space(checked(H5Screate_simple(1, dims, nullptr), "dataspace"), H5Sclose);
  H5Handle ds(checked(H5Dcreate2(loc, name.c_str(), H5T_NATIVE_LLONG, space.get(), H5P_DEFAULT,
                                 H5P_DEFAULT, H5P_DEFAULT), "create dataset " + name), H5Dclose);
  if (!data.empty()) check(H5Dwrite(ds.get(), H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), "write " + name);
}

std::vector<double> read_doubles(hid_t loc, const std::string& name, std::size_t& rows, std::size_t& cols) {
  H5Handle ds(checked(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), "open dataset " + name), H5Dclose);
  H5Handle space(checked(H5Dget_space(ds.get()), "dataspace of " + name), H5Sclose);
  hsize_t dims[2] = {0, 1};
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 1 || rank > 2) throw std::runtime_error("HDF5: dataset " + name + " is not 1-D or 2-D");
  check(H5Sget_simple_extent_dims(space.get(), dims, nullptr), "dimensions of " + name);
  rows = dims[0];
  cols = rank == 2 ? dims[1] : 1;
  std::vector<double> out(rows * cols);
  if (!out.empty()) check(H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "read " + name);
  return out;
}

std::vector<long long> read_ints(hid_t loc, const std::string& name) {
  H5Handle ds(checked(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), "open dataset " + name), H5Dclose);
  H5Handle space(checked(H5Dget_space(ds.get()), "dataspace of " + name), H5Sclose);
  if (H5Sget_simple_extent_ndims(space.get()) != 1) throw std::runtime_error("HDF5: dataset " + name + " is not 1-D");
  hsize_t n = 0;
  check(H5Sget_simple_extent_dims(space.get(), &n, nullptr), "dimensions of " + name);
  std::vector<long long> out(n);
  if (n > 0) check(H5Dread(ds.get(), H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "read " + name);
  return out;
}

std::vector<std::string> member_names(hid_t group) {
  H5G_info_t info;
  check(H5Gget_info(group, &info), "group info");
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t len = H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (len < 0) throw std::runtime_error("HDF5: cannot list a group");
    std::string name(static_cast<std::size_t>(len) + 1, '\0');
    if (H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(), H5P_DEFAULT) < 0)
      fail("list a group");
    name.resize(static_cast<std::size_t>(len));
    names.push_back(name);
  }
  return names;
}

void write_attribute(hid_t loc, const std::string& name, double value) {
  H5Handle space(checked(H5Screate(H5S_SCALAR), "dataspace"), H5Sclose);
  H5Handle a(checked(H5Acreate2(loc, name.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                     "attribute " + name), H5Aclose);
  check(H5Awrite(a.get(), H5T_NATIVE_DOUBLE, &value), "write attribute " + name);
}

void write_attribute(hid_t loc, const std::string& name, const std::string& value) {
  H5Handle type(checked(H5Tcopy(H5T_C_S1), "string type"), H5Tclose);
  check(H5Tset_size(type.get(), value.empty() ? 1 : value.size()), "string type");
  H5Handle space(checked(H5Screate(H5S_SCALAR), "dataspace"), H5Sclose);
  H5Handle a(checked(H5Acreate2(loc, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                     "attribute " + name), H5Aclose);
  const std::string v = value.empty() ? std::string(1, '\0') : value;
  check(H5Awrite(a.get(), type.get(), v.data()), "write attribute " + name);
}

void write_int_attribute(hid_t loc, const std::string& name, std::int64_t value) {
  H5Handle space(checked(H5Screate(H5S_SCALAR), "dataspace"), H5Sclose);
  H5Handle a(checked(H5Acreate2(loc, name.c_str(), H5T_NATIVE_INT64, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                     "attribute " + name), H5Aclose);
  check(H5Awrite(a.get(), H5T_NATIVE_INT64, &value), "write attribute " + name);
}

std::int64_t read_int_attribute(hid_t loc, const std::string& name) {
  H5Handle a(checked(H5Aopen(loc, name.c_str(), H5P_DEFAULT), "open attribute " + name), H5Aclose);
  std::int64_t v = 0;
  check(H5Aread(a.get(), H5T_NATIVE_INT64, &v), "read attribute " + name);
  return v;
}

bool has_attribute(hid_t loc, const std::string& name) { return H5Aexists(loc, name.c_str()) > 0; }

double read_attribute_double(hid_t loc, const std::string& name) {
  H5Handle a(checked(H5Aopen(loc, name.c_str(), H5P_DEFAULT), "open attribute " + name), H5Aclose);
  double v = 0;
  check(H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v), "read attribute " + name);
  return v;
}

std::string read_attribute_string(hid_t loc, const std::string& name) {
  H5Handle a(checked(H5Aopen(loc, name.c_str(), H5P_DEFAULT), "open attribute " + name), H5Aclose);
  H5Handle type(checked(H5Aget_type(a.get()), "type of attribute " + name), H5Tclose);
  const std::size_t n = H5Tget_size(type.get());
  if (n == 0 || H5Tget_class(type.get()) != H5T_STRING) throw std::runtime_error("HDF5: attribute " + name + " is not a string");
  std::string v(n, '\0');
  check(H5Aread(a.get(), type.get(), v.data()), "read attribute " + name);
  while (!v.empty() && v.back() == '\0') v.pop_back();
  return v;
}

AppendableSeries::AppendableSeries(hid_t loc, const std::string& name) {
  const hsize_t dims[1] = {0}, maxdims[1] = {H5S_UNLIMITED}, chunk[1] = {1024};
  H5Handle space(checked(H5Screate_simple(1, dims, maxdims), "dataspace"), H5Sclose);
  H5Handle plist(checked(H5Pcreate(H5P_DATASET_CREATE), "property list"), H5Pclose);
  check(H5Pset_chunk(plist.get(), 1, chunk), "chunking of " + name);
  dataset_ = H5Handle(checked(H5Dcreate2(loc, name.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT,
                                         plist.get(), H5P_DEFAULT), "create series " + name), H5Dclose);
}

AppendableSeries::AppendableSeries(hid_t loc, const std::string& name, std::size_t keep) {
  dataset_ = H5Handle(checked(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), "open series " + name), H5Dclose);
  H5Handle space(checked(H5Dget_space(dataset_.get()), "dataspace of " + name), H5Sclose);
  hsize_t n = 0;
  check(H5Sget_simple_extent_dims(space.get(), &n, nullptr), "dimensions of " + name);
  if (n < keep)
    throw std::runtime_error("series " + name + " has " + std::to_string(n) + " values, the checkpoint expects " +
                             std::to_string(keep));
  const hsize_t size[1] = {keep};
  check(H5Dset_extent(dataset_.get(), size), "truncate series " + name);
  size_ = keep;
}

void AppendableSeries::append(const std::vector<double>& values) {
  if (values.empty()) return;
  const hsize_t newsize[1] = {size_ + values.size()};
  check(H5Dset_extent(dataset_.get(), newsize), "extend series");
  H5Handle fspace(checked(H5Dget_space(dataset_.get()), "dataspace"), H5Sclose);
  const hsize_t start[1] = {size_}, count[1] = {values.size()};
  check(H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), "select rows");
  H5Handle mspace(checked(H5Screate_simple(1, count, nullptr), "dataspace"), H5Sclose);
  check(H5Dwrite(dataset_.get(), H5T_NATIVE_DOUBLE, mspace.get(), fspace.get(), H5P_DEFAULT, values.data()),
        "append series");
  size_ += values.size();
}

}  // namespace drumroll::io
