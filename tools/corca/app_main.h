// The corca command line as a function, so that its CLI11 code compiles with the rest of the
// command line (corca_app) and the executable's own main() is one line.
#pragma once

namespace corca::cli {

int appMain(int argc, char** argv);

}  // namespace corca::cli
