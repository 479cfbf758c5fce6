// Writes the track sidecar (apex_park.toml): spawn, gates, centreline and test areas in the apex world frame.
#pragma once

#include <string>
#include <vector>

#include "circuit.h"
#include "layout.h"
#include "test_area.h"

namespace trackgen {

void write_sidecar(const std::string& path, const Layout& layout, const std::vector<TestArea>& areas);

// Spawn distance behind the gate [m].
constexpr double kSpawnBehindGate = 40.0;

}  // namespace trackgen
