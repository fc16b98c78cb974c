/* ----------------------------------------------------------------------
   cement-build: the paper's atoms, columns and walls as LAMMPS files.
   See cement-build --help and doc/builders.md.
------------------------------------------------------------------------- */

#include "cli.h"

#include <iostream>

int main(int argc, char **argv)
{
  std::vector<std::string> args(argv + 1, argv + argc);
  return CementBuild::run_cli(args, std::cout, std::cerr);
}
