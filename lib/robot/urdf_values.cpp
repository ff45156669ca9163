#include "robot/urdf_values.h"

#include <tinyxml.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "core/error.h"

namespace csi::robot {
namespace {

// One numeric attribute: `count` numbers, each in [lower, upper] (above lower when `open`).
struct Rule {
  const char* element;
  const char* attribute;
  int count;
  double lower, upper;
  bool open;  // lower bound exclusive: a size must be positive
};

// The bounds: physical for robots from a hand to a truck, in SI units (kg, m, rad, kg m^2, N m,
// rad/s). docs/errors.md holds this table as UrdfValueTable writes it (tests/robot).
constexpr Rule kRules[] = {
    {"mass", "value", 1, 0, 1e5, false},
    {"inertia", "ixx", 1, 0, 1e5, false},
    {"inertia", "iyy", 1, 0, 1e5, false},
    {"inertia", "izz", 1, 0, 1e5, false},
    {"inertia", "ixy", 1, -1e5, 1e5, false},
    {"inertia", "ixz", 1, -1e5, 1e5, false},
    {"inertia", "iyz", 1, -1e5, 1e5, false},
    {"origin", "xyz", 3, -1e3, 1e3, false},
    {"origin", "rpy", 3, -1e3, 1e3, false},
    {"box", "size", 3, 0, 1e3, true},
    {"sphere", "radius", 1, 0, 1e3, true},
    {"cylinder", "radius", 1, 0, 1e3, true},
    {"cylinder", "length", 1, 0, 1e3, true},
    {"capsule", "radius", 1, 0, 1e3, true},
    {"capsule", "length", 1, 0, 1e3, true},
    {"mesh", "scale", 3, -1e3, 1e3, false},
    {"axis", "xyz", 3, -1e3, 1e3, false},
    {"limit", "lower", 1, -1e4, 1e4, false},
    {"limit", "upper", 1, -1e4, 1e4, false},
    {"limit", "effort", 1, 0, 1e7, false},
    {"limit", "velocity", 1, 0, 1e7, false},
    {"dynamics", "damping", 1, 0, 1e6, false},
    {"dynamics", "friction", 1, 0, 1e6, false},
};

std::string Bound(const Rule& r) {
  std::ostringstream text;
  text << (r.open ? "(" : "[") << r.lower << ", " << r.upper << "]";
  return text.str();
}

void CheckElement(const TiXmlElement* e, const std::string& path) {
  for (const Rule& rule : kRules) {
    if (std::string(e->Value()) != rule.element) continue;
    const char* text = e->Attribute(rule.attribute);
    if (!text) continue;  // urdfdom's default
    std::istringstream in(text);
    std::vector<double> values;
    bool numbers = true;
    for (std::string token; in >> token;) {
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      numbers = numbers && end != token.c_str() && *end == '\0';
      values.push_back(v);
    }
    bool ok = numbers && static_cast<int>(values.size()) == rule.count;
    for (double v : values) ok = ok && std::isfinite(v) && v <= rule.upper && (rule.open ? v > rule.lower : v >= rule.lower);
    if (!ok) {
      throw core::FormatError("'" + path + "' line " + std::to_string(e->Row()) + ": <" + rule.element + " " +
                                  rule.attribute + "=\"" + std::string(text).substr(0, 60) + "\"> is not " +
                                  (rule.count == 1 ? "a number" : std::to_string(rule.count) + " numbers") + " in " +
                                  Bound(rule),
                              "URDF numbers are finite SI values (kg, m, rad)");
    }
  }
  for (const TiXmlElement* child = e->FirstChildElement(); child; child = child->NextSiblingElement()) {
    CheckElement(child, path);
  }
}

}  // namespace

std::string UrdfValueTable() {
  std::ostringstream table;
  table << "| element | attribute | numbers | bound |\n|---|---|---|---|\n";
  for (const Rule& r : kRules) table << "| `" << r.element << "` | `" << r.attribute << "` | " << r.count << " | " << Bound(r) << " |\n";
  return table.str();
}

void CheckUrdfValues(const std::string& xml, const std::string& path) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error() || !doc.RootElement()) return;  // urdfdom reports a broken file in its own words
  CheckElement(doc.RootElement(), path);
}

}  // namespace csi::robot
