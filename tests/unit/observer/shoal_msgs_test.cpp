// ros2/shoal_msgs/msg/*.msg against idl/*.idl: every IDL struct has a .msg of
// the same name with the same fields in the same order and the ROS 2 type
// that has the IDL type's CDR layout (an IDL enum travels as 4 bytes, so its
// .msg field is uint32 and the enumerators are constants of that value). With
// the same field sequence, XCDR1 gives the same bytes, so a ROS 2 node built
// from the package reads what shoal publishes. Also the ros2msg schema text.

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "shoal/observer/shoal_msgs.hpp"

namespace shoal::observer {
namespace {

namespace fs = std::filesystem;
using Fields = std::vector<std::pair<std::string, std::string>>;  // (type, name)

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Idl {
  std::map<std::string, std::vector<std::string>> enums;  // name -> enumerators in order
  std::map<std::string, Fields> structs;                  // name -> fields (IDL types)
};

Idl parse_idl_dir(const fs::path& dir) {
  Idl idl;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".idl") continue;
    std::string text = read(entry.path());
    text = std::regex_replace(text, std::regex("//[^\n]*"), "");
    text = std::regex_replace(text, std::regex("#[^\n]*"), "");
    const std::regex enum_re(R"(enum\s+(\w+)\s*\{([^}]*)\})");
    for (std::sregex_iterator it(text.begin(), text.end(), enum_re), end; it != end; ++it) {
      std::vector<std::string> names;
      const std::string body = (*it)[2];
      const std::regex word(R"(\w+)");
      for (std::sregex_iterator w(body.begin(), body.end(), word); w != end; ++w) names.push_back(w->str());
      idl.enums[(*it)[1]] = names;
    }
    const std::regex struct_re(R"(struct\s+(\w+)\s*\{([^}]*)\})");
    for (std::sregex_iterator it(text.begin(), text.end(), struct_re), end; it != end; ++it) {
      Fields fields;
      std::stringstream body((*it)[2].str());
      std::string decl;
      while (std::getline(body, decl, ';')) {
        decl = std::regex_replace(decl, std::regex(R"(\s+)"), " ");
        decl = std::regex_replace(decl, std::regex(R"(^ | $)"), "");
        if (decl.empty()) continue;
        const auto space = decl.rfind(' ');
        fields.emplace_back(decl.substr(0, space), decl.substr(space + 1));
      }
      idl.structs[(*it)[1]] = fields;
    }
  }
  return idl;
}

/// The ROS 2 .msg type with the CDR layout of an IDL type.
std::string msg_type(const Idl& idl, const std::string& t) {
  static const std::map<std::string, std::string> primitive{
      {"boolean", "bool"},  {"octet", "uint8"},   {"short", "int16"},     {"unsigned short", "uint16"},
      {"long", "int32"},    {"unsigned long", "uint32"},                  {"long long", "int64"},
      {"unsigned long long", "uint64"},           {"float", "float32"},   {"double", "float64"},
      {"string", "string"}};
  std::smatch m;
  if (std::regex_match(t, m, std::regex(R"(sequence ?< ?(.+?) ?>)"))) return msg_type(idl, m[1]) + "[]";
  if (const auto p = primitive.find(t); p != primitive.end()) return p->second;
  if (idl.enums.count(t)) return "uint32";
  return t;  // a struct: a message of the package
}

struct Msg {
  Fields fields;
  std::map<std::string, std::pair<std::string, long>> constants;  // name -> (type, value)
};

Msg parse_msg(const fs::path& p) {
  Msg msg;
  std::stringstream in(read(p));
  std::string line;
  const std::regex constant(R"(^(\w+)\s+([A-Z][A-Z0-9_]*)\s*=\s*(-?\d+)\s*$)");
  const std::regex field(R"(^([\w/]+(?:\[\])?)\s+([a-z][a-z0-9_]*)\s*$)");
  while (std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::smatch m;
    if (std::regex_match(line, m, constant)) {
      msg.constants[m[2]] = {m[1], std::stol(m[3])};
    } else if (std::regex_match(line, m, field)) {
      msg.fields.emplace_back(m[1], m[2]);
    } else {
      ADD_FAILURE() << p << ": cannot parse line '" << line << "'";
    }
  }
  return msg;
}

const fs::path kSource = SHOAL_SOURCE_DIR;

TEST(ShoalMsgsPackage, GivenEveryIdlStructThenItsMsgHasTheSameFieldsInTheSameOrderWithTheSameLayout) {
  const Idl idl = parse_idl_dir(kSource / "idl");
  ASSERT_GE(idl.structs.size(), 10U) << "the IDL parser found too few structs";
  ASSERT_TRUE(idl.structs.count("SensorView") && idl.structs.count("WorldState") && idl.enums.count("Mode"));
  for (const auto& [name, fields] : idl.structs) {
    const fs::path msg_path = kSource / "ros2/shoal_msgs/msg" / (name + ".msg");
    ASSERT_TRUE(fs::exists(msg_path)) << "no " << msg_path << " for IDL struct " << name;
    const Msg msg = parse_msg(msg_path);
    ASSERT_EQ(msg.fields.size(), fields.size()) << name << ": field count";
    for (std::size_t k = 0; k < fields.size(); ++k) {
      EXPECT_EQ(msg.fields[k].second, fields[k].second) << name << " field " << k;
      EXPECT_EQ(msg.fields[k].first, msg_type(idl, fields[k].first))
          << name << "." << fields[k].second << ": IDL " << fields[k].first;
      // Every enum field comes with its enumerators as uint32 constants of the same value.
      if (const auto e = idl.enums.find(fields[k].first); e != idl.enums.end()) {
        for (std::size_t v = 0; v < e->second.size(); ++v) {
          const auto c = msg.constants.find(e->second[v]);
          ASSERT_NE(c, msg.constants.end()) << name << ".msg lacks constant " << e->second[v];
          EXPECT_EQ(c->second.first, "uint32") << name << "." << e->second[v];
          EXPECT_EQ(c->second.second, static_cast<long>(v)) << name << "." << e->second[v];
        }
      }
    }
  }
  // And no .msg without an IDL struct (the package mirrors the contract, nothing more).
  for (const auto& entry : fs::directory_iterator(kSource / "ros2/shoal_msgs/msg")) {
    EXPECT_TRUE(idl.structs.count(entry.path().stem().string())) << entry.path() << " has no IDL struct";
  }
}

TEST(ShoalMsgsPackage, GivenThePackageThenItsCMakeListsGeneratesEveryMsg) {
  const std::string cmake = read(kSource / "ros2/shoal_msgs/CMakeLists.txt");
  for (const auto& entry : fs::directory_iterator(kSource / "ros2/shoal_msgs/msg")) {
    EXPECT_NE(cmake.find("msg/" + entry.path().filename().string()), std::string::npos) << entry.path();
  }
  EXPECT_NE(read(kSource / "ros2/shoal_msgs/package.xml").find("<name>shoal_msgs</name>"), std::string::npos);
}

TEST(ShoalMsgsSchema, GivenWorldStateThenTheSchemaIsItsMsgThenEachUsedMessageOnce) {
  const std::string schema = shoal_msgs::ros2msg_schema("WorldState");
  const std::string rule(80, '=');
  EXPECT_EQ(schema.rfind(read(kSource / "ros2/shoal_msgs/msg/WorldState.msg"), 0), 0U) << "starts with its own .msg";
  for (const char* dep : {"RobotState", "ObstaclePosition", "WorldEvent"}) {
    const std::string block = rule + "\nMSG: shoal_msgs/" + dep + "\n";
    const auto at = schema.find(block);
    ASSERT_NE(at, std::string::npos) << dep;
    EXPECT_EQ(schema.find(block, at + 1), std::string::npos) << dep << " twice";
    EXPECT_NE(schema.find(read(kSource / "ros2/shoal_msgs/msg" / (std::string(dep) + ".msg")), at), std::string::npos);
  }
  EXPECT_EQ(schema.find("MSG: shoal_msgs/SensorView"), std::string::npos) << "only what WorldState uses";
}

TEST(ShoalMsgsSchema, GivenSensorViewThenNestedMessagesAreIncluded) {
  const std::string schema = shoal_msgs::ros2msg_schema("SensorView");
  for (const char* dep : {"Arena", "Pose", "SensedRobot", "SensedObstacle", "SensedThreat"}) {
    EXPECT_NE(schema.find(std::string("MSG: shoal_msgs/") + dep + "\n"), std::string::npos) << dep;
  }
  EXPECT_THROW(shoal_msgs::ros2msg_schema("NoSuchMessage"), std::invalid_argument);
}

}  // namespace
}  // namespace shoal::observer
