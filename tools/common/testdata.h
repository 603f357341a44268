// main() of the programs that write the CLI tests' input files (qmap-compare-testdata,
// qmap-mesh-testdata), run by CTest as a fixture.
#pragma once

#include <functional>
#include <string>

namespace qmap::tool {

// `PROGRAM DIR`: creates DIR (and its parents) and calls write(DIR + "/"), which writes the
// files and reports any failure itself. Returns 0 when write() returns true, 1 when it
// returns false, 2 (after "usage: PROGRAM DIR" on stderr) for any other command line.
int testdata_main(int argc, char** argv, const char* program,
                  const std::function<bool(const std::string& dir)>& write);

}  // namespace qmap::tool
