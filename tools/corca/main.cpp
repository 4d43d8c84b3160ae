// corca: run, sweep, benchmark and render multi-agent navigation instances.
#include "tools/corca/app_main.h"

int main(int argc, char** argv) {
  return corca::cli::appMain(argc, argv);
}
