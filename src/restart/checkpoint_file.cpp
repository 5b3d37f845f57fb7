#include "restart/checkpoint_file.hpp"

#include <zlib.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "io/durable_file.hpp"
#include "io/hdf5_file.hpp"
#include "restart/build_id.hpp"

namespace drumroll::restart {

namespace fs = std::filesystem;

std::uint32_t crc32_of(const void* data, std::size_t bytes, std::uint32_t crc) {
  return static_cast<std::uint32_t>(::crc32_z(crc, static_cast<const Bytef*>(data), bytes));
}

namespace {

std::string keys_text(const std::vector<std::pair<std::string, std::string>>& keys) {
  std::string t;
  for (const auto& [k, v] : keys) t += k + " = " + v + "\n";
  return t;
}

std::vector<std::pair<std::string, std::string>> keys_from(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> keys;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find(" = ");
    if (eq != std::string::npos) keys.emplace_back(line.substr(0, eq), line.substr(eq + 3));
  }
  return keys;
}

template <class T>
std::uint32_t crc_of(const std::vector<T>& v) {
  return crc32_of(v.data(), v.size() * sizeof(T));
}

// The file's checksum: the header's fields and every entry's name and CRC, in name order (the
// entries' own CRCs cover their bytes), so a changed header, a lost or an added entry shows.
class FileChecksum {
 public:
  explicit FileChecksum(const CheckpointHeader& h) : format_(h.format) {
    text(std::to_string(h.format)), text(h.drumroll_version), text(h.build), text(h.scenario_file);
    text(keys_text(h.scenario_keys)), bytes(&h.time, sizeof h.time), bytes(&h.steps, sizeof h.steps);
  }
  void entry(const std::string& group, const std::string& key, std::uint32_t crc) {
    text(group + "/" + key), bytes(&crc, sizeof crc);
  }
  std::int64_t value() const { return crc_; }
  int format() const { return format_; }

 private:
  int format_;
  void text(const std::string& s) { bytes(s.c_str(), s.size() + 1); }
  void bytes(const void* p, std::size_t n) { crc_ = crc32_of(p, n, crc_); }
  std::uint32_t crc_ = 0;
};

constexpr const char* kCrc = "crc32";
constexpr const char* kChecksum = "checksum";

void write_entry(hid_t g, const std::string& k, const std::vector<double>& v) {
  io::write_matrix(g, k, v.data(), v.size(), 1);
}
void write_entry(hid_t g, const std::string& k, const std::vector<std::int64_t>& v) {
  io::write_ints(g, k, std::vector<long long>(v.begin(), v.end()));
}

template <class Map>
void write_group(hid_t f, const char* name, const Map& entries, FileChecksum& sum) {
  io::H5Handle g = io::create_group(f, name);
  for (const auto& [k, v] : entries) {
    write_entry(g.get(), k, v);
    const std::uint32_t crc = crc_of(v);
    io::H5Handle ds(H5Dopen2(g.get(), k.c_str(), H5P_DEFAULT), H5Dclose);
    if (!ds.valid()) throw std::runtime_error("HDF5: reopen dataset " + k + " failed");
    io::write_int_attribute(ds.get(), kCrc, crc);
    ds.close("close dataset " + k);
    sum.entry(name, k, crc);
  }
  g.close(std::string("close group ") + name);
}

}  // namespace

std::string checkpoint_path(const std::string& dir) { return dir + "/checkpoint.h5"; }

void write_checkpoint(const std::string& path, const CheckpointHeader& h, const StateArchive& state) {
  const std::string tmp = path + ".tmp";
  try {
    io::H5Handle f = io::create_file(tmp);
    io::write_attribute(f.get(), "format", static_cast<double>(h.format));
    io::write_attribute(f.get(), "drumroll_version", h.drumroll_version);
    io::write_attribute(f.get(), "build", h.build);
    io::write_attribute(f.get(), "scenario_file", h.scenario_file);
    io::write_attribute(f.get(), "scenario_keys", keys_text(h.scenario_keys));
    io::write_attribute(f.get(), "time", h.time);
    io::write_attribute(f.get(), "steps", static_cast<double>(h.steps));
    FileChecksum sum(h);
    write_group(f.get(), "reals", state.reals, sum);
    write_group(f.get(), "ints", state.ints, sum);
    io::write_int_attribute(f.get(), kChecksum, sum.value());
    // H5Fclose writes what HDF5 still holds: its failure (a full disk) is a failed checkpoint.
    f.close("close " + tmp);
    io::sync_file(tmp);
  } catch (const std::exception& e) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw io::WriteError("writing the checkpoint " + tmp + " failed (" + e.what() + "); " + path +
                         " is left as it was");
  }
  io::durable_rename(tmp, path);
}

namespace {

[[noreturn]] void corrupt(const std::string& path, const std::string& why) {
  throw CheckpointError(path + ": the checkpoint is corrupt (" + why +
                        "); resume from an intact copy, or start the run again");
}

CheckpointHeader read_header(hid_t f, const std::string& path) {
  if (!io::exists(f, "/reals") || !io::exists(f, "/ints")) throw CheckpointError(path + ": not a drumroll checkpoint");
  CheckpointHeader h;
  h.format = static_cast<int>(io::read_attribute_double(f, "format"));
  if (h.format < kOldestCheckpointFormat || h.format > kCheckpointFormat)
    throw CheckpointError(path + ": checkpoint format " + std::to_string(h.format) + ", this build reads formats " +
                          std::to_string(kOldestCheckpointFormat) + "-" + std::to_string(kCheckpointFormat) +
                          " (written by another version of drumroll)");
  h.drumroll_version = io::read_attribute_string(f, "drumroll_version");
  if (h.format >= 2) h.build = io::read_attribute_string(f, "build");
  h.scenario_file = io::read_attribute_string(f, "scenario_file");
  h.scenario_keys = keys_from(io::read_attribute_string(f, "scenario_keys"));
  h.time = io::read_attribute_double(f, "time");
  h.steps = static_cast<std::int64_t>(io::read_attribute_double(f, "steps"));
  return h;
}

// Reads the stored CRC of every entry of a group into the file checksum; with `state`, also
// reads each entry and checks its bytes against its CRC.
void verify_group(hid_t f, const char* name, FileChecksum& sum, const std::string& path, StateArchive* state) {
  io::H5Handle g = io::open_group(f, name);
  for (const std::string& k : io::member_names(g.get())) {
    io::H5Handle ds(H5Dopen2(g.get(), k.c_str(), H5P_DEFAULT), H5Dclose);
    if (!ds.valid()) throw std::runtime_error("HDF5: open dataset " + k + " failed");
    const bool checked = sum.format() >= 2;  // format 1 has no checksums
    if (checked && !io::has_attribute(ds.get(), kCrc)) corrupt(path, "entry '" + k + "' has no checksum");
    const auto stored = checked ? static_cast<std::uint32_t>(io::read_int_attribute(ds.get(), kCrc)) : 0u;
    ds.reset();
    sum.entry(name, k, stored);
    if (!state) continue;
    std::uint32_t actual = 0;
    if (std::strcmp(name, "reals") == 0) {
      std::size_t rows = 0, cols = 0;
      auto v = io::read_doubles(g.get(), k, rows, cols);
      actual = crc_of(v);
      state->reals[k] = std::move(v);
    } else {
      const auto v = io::read_ints(g.get(), k);
      std::vector<std::int64_t> w(v.begin(), v.end());
      actual = crc_of(w);
      state->ints[k] = std::move(w);
    }
    if (checked && actual != stored) {
      char text[96];
      std::snprintf(text, sizeof text, "stored CRC-32 %08x, its bytes give %08x", stored, actual);
      corrupt(path, "entry '" + k + "' does not match its checksum: " + text);
    }
  }
}

void verify_file(hid_t f, const FileChecksum& sum, const std::string& path) {
  if (sum.format() < 2) return;
  if (!io::has_attribute(f, kChecksum)) corrupt(path, "it has no checksum");
  if (io::read_int_attribute(f, kChecksum) != sum.value())
    corrupt(path, "its header or its list of entries does not match the file's checksum");
}

bool has_hdf5_signature(const std::string& path) {
  static const char kSignature[8] = {'\x89', 'H', 'D', 'F', '\r', '\n', '\x1a', '\n'};
  char head[8] = {};
  std::ifstream in(path, std::ios::binary);
  return in.read(head, sizeof head) && std::memcmp(head, kSignature, sizeof head) == 0;
}

template <class F>
auto reading(const std::string& path, F&& body) {
  if (!fs::exists(path))
    throw CheckpointError(path + ": no checkpoint here (a run writes one with output.checkpoint_every, and on SIGINT/SIGTERM)");
  io::H5Handle f;
  try {
    f = io::open_file(path, false);
  } catch (const std::exception& e) {
    std::string why = e.what();
    if (why.rfind(path + ": ", 0) == 0) why.erase(0, path.size() + 2);
    if (has_hdf5_signature(path)) corrupt(path, "an HDF5 file that cannot be opened, truncated or damaged: " + why);
    throw CheckpointError(path + ": cannot read the checkpoint: not an HDF5 file (corrupt, or not a checkpoint)");
  }
  try {
    return body(f.get());
  } catch (const CheckpointError&) {
    throw;
  } catch (const std::exception& e) {
    corrupt(path, e.what());
  }
}

}  // namespace

CheckpointHeader read_checkpoint_header(const std::string& path) {
  return reading(path, [&](hid_t f) {
    CheckpointHeader h = read_header(f, path);
    FileChecksum sum(h);
    verify_group(f, "reals", sum, path, nullptr);
    verify_group(f, "ints", sum, path, nullptr);
    verify_file(f, sum, path);
    return h;
  });
}

Checkpoint read_checkpoint(const std::string& path) {
  return reading(path, [&](hid_t f) {
    Checkpoint c;
    c.header = read_header(f, path);
    FileChecksum sum(c.header);
    verify_group(f, "reals", sum, path, &c.state);
    verify_group(f, "ints", sum, path, &c.state);
    verify_file(f, sum, path);
    return c;
  });
}

std::string check_compatible(const CheckpointHeader& saved, const std::string& path, const std::string& version,
                             const std::vector<std::pair<std::string, std::string>>& scenario_keys,
                             bool accept_other_build) {
  if (saved.format < kOldestCheckpointFormat || saved.format > kCheckpointFormat)
    throw CheckpointError(path + ": checkpoint format " + std::to_string(saved.format) + ", this build reads formats " +
                          std::to_string(kOldestCheckpointFormat) + "-" + std::to_string(kCheckpointFormat));
  const std::map<std::string, std::string> a(saved.scenario_keys.begin(), saved.scenario_keys.end());
  const std::map<std::string, std::string> b(scenario_keys.begin(), scenario_keys.end());
  std::vector<std::string> diffs;
  for (const auto& [k, v] : a) {
    const auto it = b.find(k);
    if (it == b.end()) diffs.push_back("'" + k + "' = " + v + " in the checkpoint, absent from the scenario");
    else if (it->second != v) diffs.push_back("'" + k + "' = " + v + " in the checkpoint, " + it->second + " in the scenario");
  }
  for (const auto& [k, v] : b)
    if (!a.count(k)) diffs.push_back("'" + k + "' = " + v + " in the scenario, absent from the checkpoint");
  if (!diffs.empty()) {
    std::string msg = path + ": the checkpoint belongs to a different scenario (written from " + saved.scenario_file + "): ";
    for (std::size_t i = 0; i < diffs.size() && i < 5; ++i) msg += (i ? "; " : "") + diffs[i];
    if (diffs.size() > 5) msg += "; and " + std::to_string(diffs.size() - 5) + " more";
    msg += ". Only [output], simulation.t_end and stop.end_run may change on a resume.";
    throw CheckpointError(msg);
  }
  // Bit-for-bit continuation holds only for the same code compiled the same way: another
  // compiler, flag, target or Bullet (whose contact manifolds are stored as raw bytes) may round
  // differently, so another build is refused unless the user accepts that.
  if (saved.drumroll_version == version && saved.build == build_identity()) return "";
  const std::string saved_build =
      saved.format < 2 ? std::string("a build before checkpoints recorded theirs, format 1, without checksums") : saved.build;
  const std::string both = "written by drumroll " + saved.drumroll_version + " [" + saved_build + "], this is drumroll " +
                           version + " [" + build_identity() + "]";
  if (!accept_other_build)
    throw CheckpointError(path + ": the checkpoint is of another build: " + both +
                          "; a resumed run continues bit for bit only on the build that wrote it "
                          "(--accept-other-build resumes anyway)");
  return path + ": resuming a checkpoint of another build (--accept-other-build): " + both +
         "; the result may differ from an uninterrupted run";
}

}  // namespace drumroll::restart
