#pragma once
// Everything a run writes into its output folder, as the run goes:
//   run.h5   /series/* (sampled every series_every, flushed regularly), /snapshots/NNNNNN/*,
//            /final/*, and any extra appendable groups (e.g. /container at full resolution);
//   run.xdmf so ParaView opens the snapshots directly (rewritten after each snapshot).
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dem/particles.hpp"
#include "io/hdf5_file.hpp"

namespace drumroll::io {

struct ParticleFields {
  // Per-particle dissipation rates averaged over the last series interval [W].
  std::vector<double> dissipation_rate_normal, dissipation_rate_tangential;
};

class AppendableTable {
 public:
  AppendableTable(hid_t file, const std::string& group, const std::vector<std::string>& columns);
  void append(const std::vector<double>& row);
  void flush();  // writes buffered rows to the file
  const std::vector<std::string>& columns() const { return columns_; }

 private:
  H5Handle group_;
  std::vector<std::string> columns_;
  std::vector<std::unique_ptr<AppendableSeries>> series_;
  std::vector<std::vector<double>> buffer_;
};

class RunOutput {
 public:
  RunOutput(const std::string& dir, const std::vector<std::string>& series_columns,
            const std::map<std::string, std::string>& attributes);
  ~RunOutput();

  void append_series(const std::vector<double>& row) { series_->append(row); }
  AppendableTable& add_table(const std::string& group, const std::vector<std::string>& columns);
  void write_snapshot(double t, const dem::Particles& p, const ParticleFields& fields);
  void write_final(double t, const dem::Particles& p, const ParticleFields& fields);
  void flush();
  void close();

  const std::string& dir() const { return dir_; }
  std::string h5_path() const { return dir_ + "/run.h5"; }

 private:
  void write_particles(hid_t group, const dem::Particles& p, const ParticleFields& fields);
  void write_xdmf() const;

  std::string dir_;
  H5Handle file_;
  std::unique_ptr<AppendableTable> series_;
  std::vector<std::unique_ptr<AppendableTable>> tables_;
  struct Grid {
    std::string path;
    double time;
    std::size_t n;
  };
  std::vector<Grid> grids_;
  std::optional<Grid> final_;
  int snapshots_ = 0;
};

}  // namespace drumroll::io
