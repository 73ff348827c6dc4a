#include "core/cli/command.h"

int main(int argc, char** argv) { return choros::cli::RunCli(argc, argv); }
