#include "io/run_output.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace drumroll::io {

namespace fs = std::filesystem;

AppendableTable::AppendableTable(hid_t file, const std::string& group, const std::vector<std::string>& columns)
    : group_(create_group(file, group)), columns_(columns), buffer_(columns.size()) {
  for (const auto& c : columns) series_.push_back(std::make_unique<AppendableSeries>(group_.get(), c));
}

void AppendableTable::append(const std::vector<double>& row) {
  for (std::size_t c = 0; c < columns_.size(); ++c) buffer_[c].push_back(c < row.size() ? row[c] : 0.0);
  if (buffer_[0].size() >= 4096) flush();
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
  fs::create_directories(dir);
  file_ = create_file(h5_path());
  for (const auto& [k, v] : attributes) write_attribute(file_.get(), k, v);
  series_ = std::make_unique<AppendableTable>(file_.get(), "series", series_columns);
  create_group(file_.get(), "snapshots");
}

RunOutput::~RunOutput() { close(); }

AppendableTable& RunOutput::add_table(const std::string& group, const std::vector<std::string>& columns) {
  tables_.push_back(std::make_unique<AppendableTable>(file_.get(), group, columns));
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
  std::snprintf(name, sizeof name, "/snapshots/%06d", snapshots_++);
  H5Handle g = create_group(file_.get(), name);
  write_attribute(g.get(), "time", t);
  write_particles(g.get(), p, fields);
  grids_.push_back({name, t, p.size()});
  flush();
  write_xdmf();
}

void RunOutput::write_final(double t, const dem::Particles& p, const ParticleFields& fields) {
  if (exists(file_.get(), "/final")) H5Ldelete(file_.get(), "/final", H5P_DEFAULT);
  H5Handle g = create_group(file_.get(), "/final");
  write_attribute(g.get(), "time", t);
  write_particles(g.get(), p, fields);
  final_ = Grid{"/final", t, p.size()};
  flush();
  write_xdmf();
}

void RunOutput::flush() {
  if (!file_.valid()) return;
  series_->flush();
  for (auto& t : tables_) t->flush();
  H5Fflush(file_.get(), H5F_SCOPE_GLOBAL);
}

void RunOutput::close() {
  if (!file_.valid()) return;
  flush();
  tables_.clear();
  series_.reset();
  file_.reset();
}

void RunOutput::write_xdmf() const {
  const std::string tmp = dir_ + "/run.xdmf.tmp";
  std::ofstream o(tmp);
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
  o.close();
  fs::rename(tmp, dir_ + "/run.xdmf");
}

}  // namespace drumroll::io
