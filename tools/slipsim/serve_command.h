#pragma once
// `slipsim serve SCENE`: the scene's SimRobot behind the real devices' protocols, so the bridge (and
// UR's and Robotiq's own clients) can talk to it: UR RTDE, primary/secondary URScript and dashboard
// (UrSimServer), the 2F-85 over the URCap socket and Modbus RTU on a pseudo-terminal, the fingertips'
// stream on a pseudo-terminal. Prints the bound ports and device paths ("name value" lines, then
// "ready"); real time, or lock-stepped to a motion client's inputs; fault options for tests.

#include <CLI/CLI.hpp>

namespace slip::cli {
void AddServeCommand(CLI::App& app);
}
