#include "calibration_log.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace shoal::study {
namespace {

using nlohmann::ordered_json;

ordered_json optional_number(const std::optional<double>& v) { return v ? ordered_json(*v) : ordered_json(nullptr); }

std::optional<double> read_optional(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
  return j.at(key).get<double>();
}

std::string csv_number(double v) { return fmt::format("{}", v); }

}  // namespace

std::vector<CaseOutcome> case_outcomes(const std::vector<RunRow>& rows) {
  std::vector<CaseOutcome> out;
  for (const auto& r : rows) {
    out.push_back({r.family, r.case_name, r.success, r.escape_time_s, r.collisions, r.robot_collisions, r.wall_contacts,
                   r.lost_members});
  }
  return out;
}

std::string evaluation_json_line(const std::vector<Dimension>& space, const Evaluation& e) {
  ordered_json j;
  j["index"] = e.index;
  j["box"] = e.box;
  ordered_json setting = ordered_json::object();
  for (std::size_t i = 0; i < space.size() && i < e.setting.size(); ++i) setting[space[i].key] = e.setting[i];
  j["setting"] = setting;
  j["overrides"] = e.overrides;
  j["params_sha256"] = e.params_sha256;
  j["runs"] = e.score.runs;
  j["successes"] = e.score.successes;
  j["success_rate"] = e.score.runs ? static_cast<double>(e.score.successes) / static_cast<double>(e.score.runs) : 0.0;
  j["mean_escape_s"] = optional_number(e.score.mean_escape_s);
  j["escaped"] = e.score.escaped;
  j["contact_free"] = e.score.contact_free;
  j["objective"] = e.objective;
  j["repeat_of"] = e.repeat_of ? ordered_json(*e.repeat_of) : ordered_json(nullptr);
  j["wall_s"] = e.wall_s;
  ordered_json cases = ordered_json::array();
  for (const auto& c : e.cases) {
    cases.push_back({{"family", c.family},
                     {"case", c.case_name},
                     {"success", c.success},
                     {"escape_time_s", optional_number(c.escape_time_s)},
                     {"collisions", c.collisions},
                     {"robot_collisions", c.robot_collisions},
                     {"wall_contacts", c.wall_contacts},
                     {"lost_members", c.lost_members}});
  }
  j["cases"] = cases;
  return j.dump();
}

Evaluation parse_evaluation_json(const std::vector<Dimension>& space, const std::string& line, const std::string& where) {
  const auto j = nlohmann::json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw std::runtime_error(where + ": not a JSON object");
  const char* field = "index";
  try {
    Evaluation e;
    e.index = j.at(field).get<int>();
    field = "box";
    e.box = j.at(field).get<std::vector<double>>();
    field = "setting";
    for (const auto& d : space) e.setting.push_back(j.at("setting").at(d.key).get<double>());
    field = "overrides";
    e.overrides = j.at(field).get<std::string>();
    field = "params_sha256";
    e.params_sha256 = j.at(field).get<std::string>();
    field = "runs";
    e.score.runs = j.at(field).get<std::size_t>();
    field = "successes";
    e.score.successes = j.at(field).get<std::size_t>();
    field = "mean_escape_s";
    e.score.mean_escape_s = read_optional(j, field);
    field = "escaped";
    e.score.escaped = j.at(field).get<std::size_t>();
    field = "contact_free";
    e.score.contact_free = j.at(field).get<std::size_t>();
    field = "objective";
    e.objective = j.at(field).get<double>();
    field = "repeat_of";
    if (!j.at(field).is_null()) e.repeat_of = j.at(field).get<int>();
    field = "wall_s";
    e.wall_s = j.at(field).get<double>();
    field = "cases";
    for (const auto& c : j.at(field)) {
      e.cases.push_back({c.at("family").get<std::string>(), c.at("case").get<std::string>(), c.at("success").get<bool>(),
                         read_optional(c, "escape_time_s"), c.at("collisions").get<int>(),
                         c.at("robot_collisions").get<int>(), c.at("wall_contacts").get<int>(),
                         c.at("lost_members").get<int>()});
    }
    if (e.box.size() != space.size()) throw std::runtime_error("box: wrong number of coordinates");
    return e;
  } catch (const nlohmann::json::exception& ex) {
    throw std::runtime_error(fmt::format("{}: {}: {}", where, field, ex.what()));
  } catch (const std::runtime_error& ex) {
    throw std::runtime_error(fmt::format("{}: {}", where, ex.what()));
  }
}

std::vector<Evaluation> read_evaluation_log(const std::vector<Dimension>& space, const std::filesystem::path& path,
                                            bool* torn) {
  if (torn) *torn = false;
  std::vector<Evaluation> out;
  std::ifstream in(path, std::ios::binary);
  if (!in) return out;
  std::vector<std::string> lines;
  std::string line;
  bool last_complete = true;
  {
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    last_complete = text.empty() || text.back() == '\n';
    std::istringstream lines_in(text);
    while (std::getline(lines_in, line)) lines.push_back(line);
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    const std::string where = fmt::format("{}:{}", path.string(), i + 1);
    const bool last = i + 1 == lines.size();
    try {
      Evaluation e = parse_evaluation_json(space, lines[i], where);
      if (last && !last_complete) throw std::runtime_error(where + ": no newline (torn append)");
      if (e.index != static_cast<int>(out.size())) {
        throw std::runtime_error(fmt::format("{}: index: {}, expected {}", where, e.index, out.size()));
      }
      out.push_back(std::move(e));
    } catch (const std::runtime_error&) {
      if (!last) throw;
      if (torn) *torn = true;  // an interrupted append: the evaluation is redone
    }
  }
  return out;
}

std::string evaluations_csv(const std::vector<Dimension>& space, const std::vector<std::string>& families,
                            const std::vector<Evaluation>& evaluations) {
  std::string out = "index,repeat_of,runs,successes,success_rate,mean_escape_s,escaped,contact_free,objective";
  for (const auto& f : families) out += ",successes_" + f;
  for (const auto& d : space) out += "," + d.key;
  out += ",params_sha256,wall_s\n";
  for (const auto& e : evaluations) {
    const auto& s = e.score;
    out += fmt::format("{},{},{},{},{},{},{},{},{}", e.index, e.repeat_of ? std::to_string(*e.repeat_of) : "", s.runs,
                       s.successes, csv_number(s.runs ? static_cast<double>(s.successes) / static_cast<double>(s.runs) : 0.0),
                       s.mean_escape_s ? csv_number(*s.mean_escape_s) : "", s.escaped, s.contact_free,
                       csv_number(e.objective));
    for (const auto& f : families) {
      int n = 0;
      for (const auto& c : e.cases) n += c.family == f && c.success ? 1 : 0;
      out += fmt::format(",{}", n);
    }
    for (std::size_t i = 0; i < space.size() && i < e.setting.size(); ++i) {
      out += ',';
      out += format_value(space[i], e.setting[i]);
    }
    out += fmt::format(",{},{}\n", e.params_sha256, csv_number(e.wall_s));
  }
  return out;
}

}  // namespace shoal::study
