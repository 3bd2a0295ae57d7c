#pragma once
// Resolution of mesh references in URDF files: package://NAME/rest, file://abs, relative paths.

#include <optional>
#include <string>

namespace slip {

/// Resolves `uri` as referenced from `urdf_file`. package://NAME/rest looks for a folder NAME,
/// first upward from the URDF's folder (the folder itself or a child NAME of any ancestor), then
/// in each entry of $SLIPSIM_PACKAGE_PATH and $ROS_PACKAGE_PATH (colon separated; an entry may be
/// the package folder or contain it). Relative paths are relative to the URDF's folder.
/// Returns the absolute path of an existing file, or nullopt.
std::optional<std::string> ResolveResourcePath(const std::string& uri, const std::string& urdf_file);

}  // namespace slip
