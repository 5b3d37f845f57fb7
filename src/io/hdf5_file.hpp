#pragma once
// Thin RAII layer over the HDF5 C API: files, groups, fixed and appendable datasets. Every
// failing call throws std::runtime_error saying what failed and why (the operating system's
// reason, e.g. "No space left on device", taken from HDF5's error stack); HDF5's own printing of
// its error stack is switched off process-wide, so a failure is reported once, by the caller.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace drumroll::io {

// Switches HDF5's automatic error printing and its exit-time clean-up off (once per process;
// every file function below calls it). Without the clean-up a file whose close failed (a full
// disk) is left as the last flush wrote it, instead of HDF5 retrying the close at exit and
// printing "infinite loop closing library"; every file is closed explicitly before that.
void init_hdf5();

class H5Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  H5Handle() = default;
  H5Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  H5Handle(H5Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = -1; }
  H5Handle& operator=(H5Handle&& o) noexcept;
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;
  ~H5Handle() { reset(); }
  void reset();  // closes, ignoring a failure (destructors and error paths)
  // Closes, throwing std::runtime_error if HDF5 fails to (for a file: its last writes failed).
  void close(const std::string& what);
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_ = -1;
  Closer closer_ = nullptr;
};

H5Handle create_file(const std::string& path);   // truncates
H5Handle open_file(const std::string& path, bool writable);
H5Handle create_group(hid_t loc, const std::string& name);
H5Handle open_group(hid_t loc, const std::string& name);
bool exists(hid_t loc, const std::string& path);

// Row-major rows x cols dataset of doubles (cols = 1 writes a 1-D dataset).
void write_matrix(hid_t loc, const std::string& name, const double* data, std::size_t rows,
                  std::size_t cols);
void write_ints(hid_t loc, const std::string& name, const std::vector<long long>& data);
std::vector<long long> read_ints(hid_t loc, const std::string& name);
// Names of the links (datasets, groups) directly inside a group, in name order.
std::vector<std::string> member_names(hid_t group);
std::vector<double> read_doubles(hid_t loc, const std::string& name, std::size_t& rows,
                                 std::size_t& cols);
void write_attribute(hid_t loc, const std::string& name, double value);
void write_attribute(hid_t loc, const std::string& name, const std::string& value);
void write_int_attribute(hid_t loc, const std::string& name, std::int64_t value);
double read_attribute_double(hid_t loc, const std::string& name);
std::string read_attribute_string(hid_t loc, const std::string& name);
std::int64_t read_int_attribute(hid_t loc, const std::string& name);
bool has_attribute(hid_t loc, const std::string& name);
// Writes the file's buffers to the operating system (H5Fflush); throws on failure.
void flush_file(hid_t file, const std::string& what);

// A 1-D dataset of doubles that grows by appending (chunked, unlimited).
class AppendableSeries {
 public:
  AppendableSeries(hid_t loc, const std::string& name);
  // Opens an existing series and cuts it back to its first `keep` values (a resumed run goes on
  // from there); throws if it holds fewer.
  AppendableSeries(hid_t loc, const std::string& name, std::size_t keep);
  void append(const std::vector<double>& values);
  std::size_t size() const { return size_; }

 private:
  H5Handle dataset_;
  std::size_t size_ = 0;
};

}  // namespace drumroll::io
