#pragma once
// `slipsim view [SCENE.yaml]`: the interactive viewer (window, HUD, controllers, keyboard mode).

#include <CLI/CLI.hpp>

namespace slip::cli {
void AddViewCommand(CLI::App& app);
}
