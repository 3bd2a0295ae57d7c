// slip_asset_gen: regenerates every project-made asset (robots, objects) under the assets folder.
//   slip_asset_gen --out DIR           write all files under DIR
//   slip_asset_gen --check --out DIR   compare with DIR byte for byte; exit 1 on any difference

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "tools/asset_gen/asset_catalog.h"
#include "tools/asset_gen/number_format.h"

namespace {

constexpr const char* kUsage =
    "usage: slip_asset_gen [--check] --out DIR\n"
    "  --out DIR   the assets folder (e.g. assets)\n"
    "  --check     do not write: compare the generated files with DIR, exit 1 on a difference\n"
    "  --quiet     no summary\n";

void PrintSummary(const std::vector<slip::asset_gen::ObjectSummary>& objects) {
  using slip::asset_gen::Trimmed;
  std::printf("%-9s %6s %6s %7s %6s %8s  %s\n", "object", "m[g]", "R[mm]", "L[mm]", "d[mm]", "rho",
              "shape");
  for (const auto& o : objects) {
    std::printf("%-9s %6s %6s %7s %6s %8s  %s\n", o.id.c_str(), Trimmed(1000 * o.mass, 0).c_str(),
                Trimmed(1000 * o.surface_radius, 1).c_str(), Trimmed(1000 * o.length, 1).c_str(),
                Trimmed(1000 * o.com_distance, 1).c_str(), Trimmed(o.density, 0).c_str(),
                o.shape.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string out;
  bool check = false, quiet = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--check") {
      check = true;
    } else if (arg == "--quiet") {
      quiet = true;
    } else if (arg == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else {
      std::fprintf(stderr, "slip_asset_gen: unknown argument '%s'\n%s", arg.c_str(), kUsage);
      return 2;
    }
  }
  if (out.empty()) {
    std::fprintf(stderr, "slip_asset_gen: --out DIR is required\n%s", kUsage);
    return 2;
  }

  try {
    std::vector<slip::asset_gen::ObjectSummary> objects;
    const slip::asset_gen::AssetFiles files = slip::asset_gen::GenerateAllAssets(&objects);
    for (const std::string& extra : slip::asset_gen::UnexpectedFiles(files, out)) {
      std::fprintf(stderr, "slip_asset_gen: note: %s/%s is not generated (stale?)\n", out.c_str(),
                   extra.c_str());
    }
    if (check) {
      const std::vector<std::string> problems = slip::asset_gen::CompareAssetFiles(files, out);
      for (const std::string& p : problems) std::fprintf(stderr, "slip_asset_gen: %s\n", p.c_str());
      if (!problems.empty()) {
        std::fprintf(stderr,
                     "slip_asset_gen: %zu of %zu files differ from the generator; regenerate with "
                     "slip_asset_gen --out %s\n",
                     problems.size(), files.size(), out.c_str());
        return 1;
      }
      if (!quiet) std::printf("slip_asset_gen: %zu files match\n", files.size());
      return 0;
    }
    slip::asset_gen::WriteAssetFiles(files, out);
    if (!quiet) {
      std::printf("slip_asset_gen: wrote %zu files under %s\n", files.size(), out.c_str());
      PrintSummary(objects);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "slip_asset_gen: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
