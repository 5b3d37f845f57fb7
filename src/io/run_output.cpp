#include "io/run_output.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>

namespace drumroll::io {

namespace fs = std::filesystem;

AppendableTable::AppendableTable(hid_t file, const std::string& group, const std::vector<std::string>& columns)
    : name_(group), group_(create_group(file, group)), columns_(columns), buffer_(columns.size()) {
  for (const auto& c : columns) series_.push_back(std::make_unique<AppendableSeries>(group_.get(), c));
}

AppendableTable::AppendableTable(hid_t file, const std::string& group, const std::vector<std::string>& columns,
                                 std::size_t rows)
    : name_(group), group_(open_group(file, group)), columns_(columns), buffer_(columns.size()) {
  for (const auto& c : columns) series_.push_back(std::make_unique<AppendableSeries>(group_.get(), c, rows));
}

std::size_t AppendableTable::rows() const { return series_.empty() ? 0 : series_[0]->size() + buffer_[0].size(); }

std::vector<double> AppendableTable::column(std::size_t c) const {
  std::size_t rows = 0, cols = 0;
  return read_doubles(group_.get(), columns_[c], rows, cols);
}

std::uint64_t AppendableTable::pending_bytes() const {
  // The rows, and a new chunk of AppendableSeries (1024 values) for every 1024 of them and
  // the one they start in.
  std::uint64_t n = 0;
  for (const auto& b : buffer_) n += (b.size() + (b.size() / 1024 + 1) * 1024) * sizeof(double);
  return n;
}

void AppendableTable::append(const std::vector<double>& row) {
  for (std::size_t c = 0; c < columns_.size(); ++c) buffer_[c].push_back(c < row.size() ? row[c] : 0.0);
}

void AppendableTable::flush() {
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    series_[c]->append(buffer_[c]);
    buffer_[c].clear();
  }
}

RunOutput::RunOutput(const std::string& dir, const std::vector<std::string>& series_columns,
                     const std::map<std::string, std::string>& attributes)
    : dir_(dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw WriteError(dir + ": cannot create the output folder: " + ec.message());
  guarded([&] {
    file_ = create_file(h5_path());
    reserve(0);
    for (const auto& [k, v] : attributes) write_attribute(file_.get(), k, v);
    series_ = std::make_unique<AppendableTable>(file_.get(), "series", series_columns);
    create_group(file_.get(), "snapshots");
    flush_file(file_.get(), "flush");
  });
}

void RunOutput::reserve(std::uint64_t bytes) {
  hsize_t size = 0;
  if (H5Fget_filesize(file_.get(), &size) < 0) throw std::runtime_error("HDF5: size of the file unknown");
  reserve_space(h5_path(), size + bytes + bytes / 8 + (std::uint64_t{1} << 18));
}

void RunOutput::make_room(std::uint64_t bytes) {
  if (failed_) throw WriteError(h5_path() + ": not written after an earlier write error");
  try {
    reserve(bytes);
  } catch (const WriteError&) {
    try {
      flush();
    } catch (const WriteError&) {
      // the first error is the one reported
    }
    failed_ = true;
    throw;
  } catch (const std::exception& e) {
    failed_ = true;
    throw WriteError(h5_path() + ": cannot write the results (" + e.what() + ")");
  }
}

std::uint64_t RunOutput::pending_bytes() const {
  std::uint64_t n = series_ ? series_->pending_bytes() : 0;
  for (const auto& t : tables_) n += t->pending_bytes();
  return n;
}

void RunOutput::guarded(const std::function<void()>& write) {
  if (failed_) throw WriteError(h5_path() + ": not written after an earlier write error");
  try {
    write();
  } catch (const WriteError&) {
    failed_ = true;
    throw;
  } catch (const std::exception& e) {
    failed_ = true;
    throw WriteError(h5_path() + ": cannot write the results (" + e.what() + ")");
  }
}

namespace {
// What write_particles stores per grain: position, velocity, angular velocity (3 each),
// orientation (4), speed, half axes (3), blockiness, shape and two dissipation rates.
constexpr std::uint64_t kValuesPerGrain = 21;
std::string table_key(const std::string& table, const std::string& column) { return "output." + table + "." + column; }
}  // namespace

RunOutput::RunOutput(const std::string& dir, const std::vector<std::string>& series_columns,
                     const std::map<std::string, std::string>& attributes, const restart::StateArchive& resume,
                     std::string& note)
    : dir_(dir), resume_(&resume) {
  const auto rows_of = [&](const std::string& table) {
    return static_cast<std::size_t>(resume.integer("output." + table + ".rows"));
  };
  const int snapshots = static_cast<int>(resume.integer("output.snapshots"));
  try {
    file_ = open_file(h5_path(), true);
    series_ = std::make_unique<AppendableTable>(file_.get(), "series", series_columns, rows_of("series"));
    reopen_snapshots(snapshots);
  } catch (const std::exception& e) {
    series_.reset();
    file_.reset();
    // The snapshots before the resume are gone with the old file; the new ones keep the numbers
    // (and so the times) they have in an uninterrupted run.
    grids_.clear();
    snapshots_ = snapshots;
    note = h5_path() + " could not be continued (" + e.what() + "); it is kept as run.h5.damaged and a new run.h5 " +
           "is built from the checkpoint's copy of the time series (snapshots before the resume are lost)";
    std::error_code ignored;
    fs::rename(h5_path(), h5_path() + ".damaged", ignored);
    guarded([&] {
      file_ = create_file(h5_path());
      for (const auto& [k, v] : attributes) write_attribute(file_.get(), k, v);
      series_ = std::make_unique<AppendableTable>(file_.get(), "series", series_columns);
      for (std::size_t r = 0; r < rows_of("series"); ++r) {
        std::vector<double> row;
        for (const auto& c : series_columns) row.push_back(resume.real_array(table_key("series", c)).at(r));
        series_->append(row);
      }
      create_group(file_.get(), "snapshots");
    });
    rebuilt_ = true;
  }
}

RunOutput::~RunOutput() {
  // Reached without close() only when the run is already ending on an error, which is the one
  // to report: a second failure here is dropped (a destructor must not throw).
  try {
    if (!failed_) close();
  } catch (...) {
  }
  tables_.clear();
  series_.reset();
  file_.reset();
  release_reserved_space(h5_path());
}

void RunOutput::reopen_snapshots(int keep) {
  if (exists(file_.get(), "/final")) H5Ldelete(file_.get(), "/final", H5P_DEFAULT);
  H5Handle g = open_group(file_.get(), "snapshots");
  for (const std::string& name : member_names(g.get())) {
    const int index = std::stoi(name);
    const std::string path = "/snapshots/" + name;
    if (index >= keep) {
      H5Ldelete(file_.get(), path.c_str(), H5P_DEFAULT);
      continue;
    }
    H5Handle s = open_group(file_.get(), path);
    std::size_t rows = 0, cols = 0;
    read_doubles(s.get(), "speed", rows, cols);
    grids_.push_back({path, read_attribute_double(s.get(), "time"), rows});
  }
  if (static_cast<int>(grids_.size()) != keep)
    throw std::runtime_error("it holds " + std::to_string(grids_.size()) + " of the checkpoint's " +
                             std::to_string(keep) + " snapshots");
  snapshots_ = keep;
}

void RunOutput::save_state(restart::StateArchive& a) {
  flush();
  guarded([&] {
    std::vector<AppendableTable*> all = {series_.get()};
    for (auto& t : tables_) all.push_back(t.get());
    for (AppendableTable* t : all) {
      a.put_int("output." + t->name() + ".rows", static_cast<std::int64_t>(t->rows()));
      for (std::size_t c = 0; c < t->columns().size(); ++c) a.put(table_key(t->name(), t->columns()[c]), t->column(c));
    }
    a.put_int("output.snapshots", snapshots_);
  });
}

AppendableTable& RunOutput::add_table(const std::string& group, const std::vector<std::string>& columns) {
  guarded([&] {
    if (!resume_) {
      tables_.push_back(std::make_unique<AppendableTable>(file_.get(), group, columns));
      return;
    }
    const auto rows = static_cast<std::size_t>(resume_->integer("output." + group + ".rows"));
    if (!rebuilt_) {
      tables_.push_back(std::make_unique<AppendableTable>(file_.get(), group, columns, rows));
      return;
    }
    tables_.push_back(std::make_unique<AppendableTable>(file_.get(), group, columns));
    for (std::size_t r = 0; r < rows; ++r) {
      std::vector<double> row;
      for (const auto& c : columns) row.push_back(resume_->real_array(table_key(group, c)).at(r));
      tables_.back()->append(row);
    }
  });
  return *tables_.back();
}

void RunOutput::write_particles(hid_t g, const dem::Particles& p, const ParticleFields& fields) {
  // Rows in creation order (particle id), whatever order the solver keeps them in.
  const std::size_t n = p.size();
  std::vector<double> x(3 * n), v(3 * n), w(3 * n), q(4 * n), h(3 * n), speed(n), nb(n), shape(n), rn(n), rt(n), id(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t r = static_cast<std::size_t>(p.props.id[i]);
    for (int k = 0; k < 3; ++k) {
      x[3 * r + k] = p.state.x[i][k];
      v[3 * r + k] = p.state.v[i][k];
      w[3 * r + k] = p.state.omega[i][k];
      h[3 * r + k] = p.props.half_axes[i][k];
    }
    const Quat& qq = p.state.q[i];
    q[4 * r] = qq.w(), q[4 * r + 1] = qq.x(), q[4 * r + 2] = qq.y(), q[4 * r + 3] = qq.z();
    speed[r] = p.state.v[i].norm();
    nb[r] = p.props.blockiness[i];
    shape[r] = static_cast<double>(p.props.shape[i]);
    rn[r] = fields.dissipation_rate_normal.empty() ? 0.0 : fields.dissipation_rate_normal[i];
    rt[r] = fields.dissipation_rate_tangential.empty() ? 0.0 : fields.dissipation_rate_tangential[i];
  }
  write_matrix(g, "position", x.data(), n, 3);
  write_matrix(g, "velocity", v.data(), n, 3);
  write_matrix(g, "angular_velocity", w.data(), n, 3);
  write_matrix(g, "orientation", q.data(), n, 4);
  write_matrix(g, "speed", speed.data(), n, 1);
  write_matrix(g, "half_axes", h.data(), n, 3);
  write_matrix(g, "blockiness", nb.data(), n, 1);
  write_matrix(g, "shape", shape.data(), n, 1);
  write_matrix(g, "dissipation_rate_normal", rn.data(), n, 1);
  write_matrix(g, "dissipation_rate_tangential", rt.data(), n, 1);
}

void RunOutput::write_snapshot(double t, const dem::Particles& p, const ParticleFields& fields) {
  char name[32];
  std::snprintf(name, sizeof name, "/snapshots/%06d", snapshots_);
  make_room(static_cast<std::uint64_t>(p.size()) * kValuesPerGrain * sizeof(double) + pending_bytes() + 65536);
  guarded([&] {
    H5Handle g = create_group(file_.get(), name);
    write_attribute(g.get(), "time", t);
    write_particles(g.get(), p, fields);
    g.close(std::string("close group ") + name);
  });
  ++snapshots_;
  grids_.push_back({name, t, p.size()});
  flush();
  write_xdmf();
}

void RunOutput::write_final(double t, const dem::Particles& p, const ParticleFields& fields) {
  make_room(static_cast<std::uint64_t>(p.size()) * kValuesPerGrain * sizeof(double) + pending_bytes() + 65536);
  guarded([&] {
    if (exists(file_.get(), "/final") && H5Ldelete(file_.get(), "/final", H5P_DEFAULT) < 0)
      throw std::runtime_error("HDF5: delete /final failed");
    H5Handle g = create_group(file_.get(), "/final");
    write_attribute(g.get(), "time", t);
    write_particles(g.get(), p, fields);
    g.close("close group /final");
  });
  final_ = Grid{"/final", t, p.size()};
  flush();
  write_xdmf();
}

void RunOutput::flush() {
  if (!file_.valid()) return;
  guarded([&] {
    reserve(pending_bytes() + 65536);
    series_->flush();
    for (auto& t : tables_) t->flush();
    flush_file(file_.get(), "flush");
  });
  last_flush_ = std::chrono::steady_clock::now();
}

void RunOutput::flush_if_due() {
  bool due = std::chrono::duration<double>(std::chrono::steady_clock::now() - last_flush_).count() >= flush_seconds_;
  // A full buffer is written with a complete flush too: each write to run.h5 ends flushed.
  due = due || (series_ && series_->full());
  for (const auto& t : tables_) due = due || t->full();
  if (due) flush();
}

void RunOutput::close() {
  if (!file_.valid()) return;
  flush();
  guarded([&] {
    // Datasets and groups first: a file closes only when nothing in it is open.
    tables_.clear();
    series_.reset();
    file_.close("close");
  });
  release_reserved_space(h5_path());
}

void RunOutput::write_xdmf() const {
  std::ostringstream o;
  o.precision(17);  // times of snapshots microseconds apart, late in a long run, stay distinct
  o << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"snapshots\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  auto item = [&](const std::string& path, const std::string& field, std::size_t n, int cols) {
    o << "      <DataItem Dimensions=\"" << n;
    if (cols > 1) o << " " << cols;
    o << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">run.h5:" << path << "/" << field << "</DataItem>\n";
  };
  auto attribute = [&](const std::string& path, const std::string& field, std::size_t n, int cols) {
    const char* type = cols == 1 ? "Scalar" : cols == 3 ? "Vector" : "Matrix";
    o << "     <Attribute Name=\"" << field << "\" AttributeType=\"" << type << "\" Center=\"Node\">\n";
    item(path, field, n, cols);
    o << "     </Attribute>\n";
  };
  std::vector<Grid> all = grids_;
  // The final state, unless the last snapshot already shows it.
  if (final_ && (all.empty() || final_->time > all.back().time)) all.push_back(*final_);
  for (const Grid& g : all) {
    o << "   <Grid Name=\"" << g.path << "\" GridType=\"Uniform\">\n"
      << "    <Time Value=\"" << g.time << "\"/>\n"
      << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << g.n << "\"/>\n"
      << "    <Geometry GeometryType=\"XYZ\">\n";
    item(g.path, "position", g.n, 3);
    o << "    </Geometry>\n";
    attribute(g.path, "velocity", g.n, 3);
    attribute(g.path, "speed", g.n, 1);
    attribute(g.path, "angular_velocity", g.n, 3);
    attribute(g.path, "orientation", g.n, 4);
    attribute(g.path, "half_axes", g.n, 3);
    attribute(g.path, "blockiness", g.n, 1);
    attribute(g.path, "shape", g.n, 1);
    attribute(g.path, "dissipation_rate_normal", g.n, 1);
    attribute(g.path, "dissipation_rate_tangential", g.n, 1);
    o << "   </Grid>\n";
  }
  o << "  </Grid>\n </Domain>\n</Xdmf>\n";
  write_file_atomically(dir_ + "/run.xdmf", o.str());
}

}  // namespace drumroll::io
