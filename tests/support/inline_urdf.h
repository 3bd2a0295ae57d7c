#pragma once
// Small robots written inline as URDF text (as MuJoCo and Drake tests do).

#include <cstdio>
#include <string>

namespace slip::testing {

/// A number with full double precision, for XML attributes.
inline std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

/// An inertial element: mass [kg], COM xyz [m], diagonal inertia [kg m^2], optional rpy [rad].
inline std::string Inertial(double mass, const std::string& xyz, double ixx, double iyy, double izz,
                            const std::string& rpy = "0 0 0") {
  return "<inertial><origin xyz=\"" + xyz + "\" rpy=\"" + rpy + "\"/><mass value=\"" + Num(mass) +
         "\"/><inertia ixx=\"" + Num(ixx) + "\" iyy=\"" + Num(iyy) + "\" izz=\"" +
         Num(izz) + "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
}

/// A single free sphere of the given mass [kg] and radius [m].
inline std::string SphereUrdf(double mass, double radius) {
  const double i = 0.4 * mass * radius * radius;
  return "<robot name=\"ball\"><link name=\"ball\">" + Inertial(mass, "0 0 0", i, i, i) +
         "<collision><geometry><sphere radius=\"" + Num(radius) +
         "\"/></geometry></collision></link></robot>";
}

}  // namespace slip::testing
