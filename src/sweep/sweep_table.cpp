#include "sweep/sweep_table.hpp"

#include <filesystem>
#include <fstream>

namespace drumroll::sweep {
namespace fs = std::filesystem;

namespace {

const char* kResultColumns[] = {"status", "stopping_distance_m", "stop_time_s", "rocking_amplitude_m", "final_x_m", "final_speed", "dissipated_total",
                                "dissipated_normal", "dissipated_tangential", "tangential_share",
                                "dissipated_rigid", "wall_time_s", "message"};

std::string csv_field(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) {
    std::string s = v.get<std::string>(), q = "\"";
    for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return q + "\"";
  }
  return v.dump();
}

// A TOML literal as JSON: numbers, booleans, quoted strings and arrays read the same in both.
nlohmann::json json_value(const std::string& literal) {
  nlohmann::json v = nlohmann::json::parse(literal, nullptr, false);
  return v.is_discarded() ? nlohmann::json(literal) : v;
}

}  // namespace

void write_table(const SweepSpec& spec, const std::vector<Case>& cases, const std::vector<nlohmann::json>& rows) {
  nlohmann::json table = nlohmann::json::array();
  for (std::size_t i = 0; i < cases.size(); ++i) {
    nlohmann::json row = {{"case", cases[i].index}, {"name", cases[i].name}};
    for (const Override& p : cases[i].parameters) row[p.key] = json_value(p.value);
    const nlohmann::json& r = rows[i];
    for (const char* k : kResultColumns) row[k] = r.is_null() ? nlohmann::json() : r.value(k, nlohmann::json());
    if (r.is_null()) row["status"] = "not run";
    table.push_back(row);
  }
  fs::create_directories(spec.out_dir);
  nlohmann::json keys = nlohmann::json::array();
  for (const std::string& k : parameter_keys(spec)) keys.push_back(k);
  const nlohmann::json doc = {{"sweep", spec.file}, {"base", spec.base_scenario}, {"parameters", keys}, {"cases", table}};
  std::ofstream(spec.out_dir + "/sweep.json") << doc.dump(2) << "\n";
  std::ofstream csv(spec.out_dir + "/sweep.csv");
  csv << "case,name";
  const std::vector<std::string> params = parameter_keys(spec);
  for (const std::string& k : params) csv << "," << k;
  for (const char* k : kResultColumns) csv << "," << k;
  csv << "\n";
  for (const nlohmann::json& row : table) {
    csv << row["case"].dump() << "," << row["name"].get<std::string>();
    for (const std::string& k : params) csv << "," << csv_field(row.value(k, nlohmann::json()));
    for (const char* k : kResultColumns) csv << "," << csv_field(row[k]);
    csv << "\n";
  }
}

}  // namespace drumroll::sweep
