// The numbers of a URDF checked before urdfdom reads them. urdfdom drops an <inertial> whose
// mass does not parse ("nan", "abc": the robot silently lost a link's mass) and believes any
// finite number (a 1e300 sphere radius made a render take 45 s). Every numeric attribute of the
// elements below must be a finite number (or the right count of them) within its bound; the
// bounds are the table in docs/errors.md ("Values a reader refuses", UrdfValueTable).
#pragma once

#include <string>

namespace csi::robot {

// Walks the parsed XML (tinyxml) and throws core::FormatError naming the file, the line, the
// element, the attribute, the value and the bound.
void CheckUrdfValues(const std::string& xml, const std::string& path);

// The bounds as a Markdown table (element, attribute, numbers, bound): docs/errors.md holds it
// verbatim, and a test fails when the two differ.
std::string UrdfValueTable();

}  // namespace csi::robot
