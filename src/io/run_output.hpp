#pragma once
// Everything a run writes into its output folder, as the run goes:
//   run.h5   /series/* (sampled every series_every), /snapshots/NNNNNN/*, /final/*, and any
//            extra appendable groups (e.g. /container at full resolution); flushed to the
//            operating system at every snapshot and checkpoint and at least every few wall
//            seconds, so a killed run loses at most those seconds of series;
//   run.xdmf so ParaView opens the snapshots directly (rewritten atomically after each snapshot).
// A failed write (full disk, file size limit) throws io::WriteError naming run.h5 (or run.xdmf)
// and the reason; the file then holds what its last flush wrote, and nothing more is written.
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dem/particles.hpp"
#include "io/durable_file.hpp"
#include "io/hdf5_file.hpp"
#include "restart/state_archive.hpp"

namespace drumroll::io {

struct ParticleFields {
  // Per-particle dissipation rates averaged over the last complete series interval [W].
  std::vector<double> dissipation_rate_normal, dissipation_rate_tangential;
};

class AppendableTable {
 public:
  AppendableTable(hid_t file, const std::string& group, const std::vector<std::string>& columns);
  // Reopens the table of a resumed run, cut back to its first `rows` rows.
  AppendableTable(hid_t file, const std::string& group, const std::vector<std::string>& columns, std::size_t rows);
  // Buffers a row; RunOutput writes the buffers (flush_if_due, flush), so that every write to
  // run.h5 goes through its error handling.
  void append(const std::vector<double>& row);
  bool full() const { return !buffer_.empty() && buffer_[0].size() >= 4096; }
  // At most what writing the buffered rows adds to the file, chunk overheads included.
  std::uint64_t pending_bytes() const;
  void flush();  // writes buffered rows to the file
  const std::vector<std::string>& columns() const { return columns_; }
  const std::string& name() const { return name_; }
  std::size_t rows() const;
  // Column c as written so far (after flush()).
  std::vector<double> column(std::size_t c) const;

 private:
  std::string name_;
  H5Handle group_;
  std::vector<std::string> columns_;
  std::vector<std::unique_ptr<AppendableSeries>> series_;
  std::vector<std::vector<double>> buffer_;
};

class RunOutput {
 public:
  RunOutput(const std::string& dir, const std::vector<std::string>& series_columns,
            const std::map<std::string, std::string>& attributes);
  // A resumed run: reopens run.h5 and cuts every table, and the snapshots, back to what the
  // checkpoint saw (save_state). If run.h5 is unreadable it is set aside as run.h5.damaged and
  // rebuilt from the tables the checkpoint holds (snapshots after it are lost); `note` says so.
  RunOutput(const std::string& dir, const std::vector<std::string>& series_columns,
            const std::map<std::string, std::string>& attributes, const restart::StateArchive& resume,
            std::string& note);
  ~RunOutput();  // closes run.h5 if close() was not called, ignoring errors (never throws)

  // Flushes, then records the tables (their contents: a copy for the rebuild) and snapshot count.
  void save_state(restart::StateArchive& a);

  void append_series(const std::vector<double>& row) { series_->append(row); }
  AppendableTable& add_table(const std::string& group, const std::vector<std::string>& columns);
  void write_snapshot(double t, const dem::Particles& p, const ParticleFields& fields);
  void write_final(double t, const dem::Particles& p, const ParticleFields& fields);
  void flush();
  // Flushes when the last flush is `flush_seconds` of wall time old or a table's buffer is
  // full; cheap to call every step.
  void flush_if_due();
  void set_flush_seconds(double seconds) { flush_seconds_ = seconds; }
  // Flushes and closes run.h5, every HDF5 call checked.
  void close();

  const std::string& dir() const { return dir_; }
  std::string h5_path() const { return dir_ + "/run.h5"; }

 private:
  void write_particles(hid_t group, const dem::Particles& p, const ParticleFields& fields);
  void write_xdmf() const;
  void reopen_snapshots(int keep);
  // Runs a write, turning an HDF5 failure into a WriteError naming run.h5; after one failure
  // run.h5 is not written again.
  void guarded(const std::function<void()>& write);
  // Reserves room in run.h5 for the next `bytes` (and a margin for HDF5's metadata) before they
  // are written, so that a full disk or a file size limit stops the run between two complete
  // flushes and run.h5 stays readable as the last one left it; a failure inside HDF5 instead can
  // leave metadata pointing past the end of the file.
  void reserve(std::uint64_t bytes);
  // reserve() for a snapshot: if there is no room for it, the buffered rows (which need far
  // less) are still flushed before the WriteError goes on.
  void make_room(std::uint64_t bytes);
  std::uint64_t pending_bytes() const;

  std::string dir_;
  const restart::StateArchive* resume_ = nullptr;
  bool rebuilt_ = false;  // resumed into a new run.h5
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
  bool failed_ = false;
  double flush_seconds_ = 5.0;
  std::chrono::steady_clock::time_point last_flush_ = std::chrono::steady_clock::now();
};

}  // namespace drumroll::io
