/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders: cement-build scene, any structure of the builder's
   atoms (and of atoms given as lists of masses and links) placed at
   positions and orientations read from a small text file, written to one
   data file, with the cement bonds between the atoms (a distance rule) or
   without them (create_bonds in LAMMPS). The format is in doc/builders.md
   ("Scenes") and in scene_format() below.

   Pipeline as for one atom: each distinct atom is built, relaxed and checked
   once (geometry -> links -> check); the copies are placed, checked for
   overlaps, cemented, and written whole or not at all.
------------------------------------------------------------------------- */

#ifndef CEMENT_BUILD_SCENE_H
#define CEMENT_BUILD_SCENE_H

#include "build_types.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace CementBuild {

// One placed atom: the line of the scene file it comes from, and its molecule ID.
struct Placement {
  int line = 0;
  int molecule = 0;
  std::string kind;
  int copy = 0, copies = 1;    // which copy of its line (repeat), from 0
};

struct Scene {
  Atom all;                        // every mass, link and cement bond of the scene
  std::vector<Placement> placed;   // per molecule ID - 1
  std::string report;              // what was built, for the terminal (units included)
  double cement_rmax = 0.0;        // 0: no cement bonds written
};

// Build the scene described by `text` (read from file `name`, for messages and for the paths of
// list atoms, which are relative to the scene file's folder). cement_rmax > 0 (the command line's
// --cement) overrides the file's "cement" line. Throws BuildError "NAME:LINE: ..." naming the field.
Scene build_scene(const std::string &text, const std::string &name, double cement_rmax = -1.0);

// the format, as --help prints it
std::string scene_format();

// cement-build scene FILE -o OUT [options]: the whole sub-command (args without "scene").
int run_scene(const std::vector<std::string> &args, std::ostream &out, std::ostream &err);

}    // namespace CementBuild

#endif
