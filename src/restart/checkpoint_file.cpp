#include "restart/checkpoint_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <sstream>

#include "io/hdf5_file.hpp"

namespace drumroll::restart {

namespace fs = std::filesystem;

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

// Makes the file's bytes durable before it is renamed into place.
void sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) throw CheckpointError("cannot reopen " + path + " to flush it to disk");
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) throw CheckpointError("cannot flush " + path + " to disk");
}

}  // namespace

std::string checkpoint_path(const std::string& dir) { return dir + "/checkpoint.h5"; }

void write_checkpoint(const std::string& path, const CheckpointHeader& h, const StateArchive& state) {
  const std::string tmp = path + ".tmp";
  try {
    io::H5Handle f = io::create_file(tmp);
    io::write_attribute(f.get(), "format", static_cast<double>(h.format));
    io::write_attribute(f.get(), "drumroll_version", h.drumroll_version);
    io::write_attribute(f.get(), "scenario_file", h.scenario_file);
    io::write_attribute(f.get(), "scenario_keys", keys_text(h.scenario_keys));
    io::write_attribute(f.get(), "time", h.time);
    io::write_attribute(f.get(), "steps", static_cast<double>(h.steps));
    {
      io::H5Handle g = io::create_group(f.get(), "reals");
      for (const auto& [k, v] : state.reals) io::write_matrix(g.get(), k, v.data(), v.size(), 1);
    }
    {
      io::H5Handle g = io::create_group(f.get(), "ints");
      for (const auto& [k, v] : state.ints) io::write_ints(g.get(), k, std::vector<long long>(v.begin(), v.end()));
    }
  } catch (const std::exception& e) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw CheckpointError("writing the checkpoint " + tmp + " failed: " + e.what());
  }
  sync_file(tmp);
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw CheckpointError("cannot move " + tmp + " to " + path + ": " + ec.message());
}

namespace {
CheckpointHeader read_header(hid_t f, const std::string& path) {
  if (!io::exists(f, "/reals") || !io::exists(f, "/ints")) throw CheckpointError(path + ": not a drumroll checkpoint");
  CheckpointHeader h;
  h.format = static_cast<int>(io::read_attribute_double(f, "format"));
  h.drumroll_version = io::read_attribute_string(f, "drumroll_version");
  h.scenario_file = io::read_attribute_string(f, "scenario_file");
  h.scenario_keys = keys_from(io::read_attribute_string(f, "scenario_keys"));
  h.time = io::read_attribute_double(f, "time");
  h.steps = static_cast<std::int64_t>(io::read_attribute_double(f, "steps"));
  return h;
}

template <class F>
auto reading(const std::string& path, F&& body) {
  if (!fs::exists(path))
    throw CheckpointError(path + ": no checkpoint here (a run writes one with output.checkpoint_every, and on SIGINT/SIGTERM)");
  try {
    io::H5Handle f = io::open_file(path, false);
    return body(f.get());
  } catch (const CheckpointError&) {
    throw;
  } catch (const std::exception& e) {
    throw CheckpointError(path + ": cannot read the checkpoint: " + e.what());
  }
}
}  // namespace

CheckpointHeader read_checkpoint_header(const std::string& path) {
  return reading(path, [&](hid_t f) { return read_header(f, path); });
}

Checkpoint read_checkpoint(const std::string& path) {
  return reading(path, [&](hid_t f) {
    Checkpoint c;
    c.header = read_header(f, path);
    io::H5Handle reals = io::open_group(f, "reals");
    for (const std::string& k : io::member_names(reals.get())) {
      std::size_t rows = 0, cols = 0;
      c.state.reals[k] = io::read_doubles(reals.get(), k, rows, cols);
    }
    io::H5Handle ints = io::open_group(f, "ints");
    for (const std::string& k : io::member_names(ints.get())) {
      const auto v = io::read_ints(ints.get(), k);
      c.state.ints[k] = std::vector<std::int64_t>(v.begin(), v.end());
    }
    return c;
  });
}

void check_compatible(const CheckpointHeader& saved, const std::string& path, const std::string& version,
                      const std::vector<std::pair<std::string, std::string>>& scenario_keys) {
  if (saved.format != kCheckpointFormat)
    throw CheckpointError(path + ": checkpoint format " + std::to_string(saved.format) + ", this build reads format " +
                          std::to_string(kCheckpointFormat));
  if (saved.drumroll_version != version)
    throw CheckpointError(path + ": written by drumroll " + saved.drumroll_version + ", this is drumroll " + version +
                          "; a restart continues bit for bit only with the build that wrote it");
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
  if (diffs.empty()) return;
  std::string msg = path + ": the checkpoint belongs to a different scenario (written from " + saved.scenario_file + "): ";
  for (std::size_t i = 0; i < diffs.size() && i < 5; ++i) msg += (i ? "; " : "") + diffs[i];
  if (diffs.size() > 5) msg += "; and " + std::to_string(diffs.size() - 5) + " more";
  msg += ". Only [output], simulation.t_end and stop.end_run may change on a resume.";
  throw CheckpointError(msg);
}

}  // namespace drumroll::restart
