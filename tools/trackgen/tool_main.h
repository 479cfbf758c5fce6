// The command line shared by the asset generators (apex_trackgen, apex_terraingen): `--out DIR`, `--help`.
#pragma once

#include <string>

namespace trackgen {

// Parses `--out DIR` (trailing slashes dropped) and runs `run(DIR)`, turning exceptions into a message and exit
// code 1; usage errors exit 2. `program` names the tool in messages.
int tool_main(int argc, char** argv, const char* program, int (*run)(const std::string& out));

}  // namespace trackgen
