#pragma once
// `slipsim render SCENE.yaml --out DIR`: headless frames (PNG), an MP4 (with ffmpeg) and a strip.

#include <CLI/CLI.hpp>

namespace slip::cli {
void AddRenderCommand(CLI::App& app);
}
