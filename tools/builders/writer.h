/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders, stage 4: LAMMPS data files, molecule files and
   the bond_coeff include file, written whole or not at all.
------------------------------------------------------------------------- */

#ifndef CEMENT_BUILD_WRITER_H
#define CEMENT_BUILD_WRITER_H

#include "build_types.h"

#include <string>
#include <utility>
#include <vector>

namespace CementBuild {

struct WriteOptions {
  int cement_types = 1;      // bond types reserved after the link types, for create_bonds
  int extra_bonds = 6;       // "extra bond per atom" headroom for the cement bonds
  int extra_specials = 6;    // "extra special per atom" headroom
  double margin = 0.0;       // box margin around the masses (0: 2 link lengths)
  bool hybrid = false;       // bond_coeff lines name the sub-style (bond_style hybrid)
  double diameter = 0.0;     // > 0: molecule files get Diameters and Masses sections, for
                             // atom_style hybrid bond sphere and fix pour (which needs them)
  double gap = 0.002;        // clearance used for the cb_pitch_* variables of the coeffs file
  std::string command;       // the command line, recorded in the files
};

// LAMMPS bond type of the first reserved cement type (= number of link types + 1).
int cement_bond_type(const Atom &a);

std::string data_file_text(const Atom &a, const WriteOptions &w);
std::string molecule_file_text(const Atom &a, const WriteOptions &w);
// bond_coeff lines of the link types and variables describing the numbering:
//   cb_link_types, cb_cement_type, cb_bond_types, cb_molecules, cb_masses, cb_mass,
//   cb_spacing, cb_gap and cb_pitch_x/y/z (distance between neighbouring copies in a wall,
//   faces cb_gap apart; z: stacked, studs / nesting masses in the atom above)
std::string coeff_file_text(const Atom &a, const WriteOptions &w);

// One output: the option that named it (for messages: "-o", "--coeffs"), its path and its text.
struct OutputFile {
  std::string option, path, text;
};

// The file an output path will replace or create, as a canonical absolute path (symbolic links and
// "..", "." resolved, also when the file does not exist yet). Throws BuildError naming the option
// and the path if it cannot be an output file: empty, a folder (or ending in '/'), a folder that
// does not exist or is not a folder, an existing file that is not a regular file (a device, a
// fifo, ...), a symbolic link to nothing.
std::string resolve_output(const std::string &option, const std::string &path);

// Throws BuildError if two of the (option, path) outputs name the same file (the same canonical
// path, or the same existing file through a hard link), naming both options; and for any output
// resolve_output() refuses. Called before anything is built, and again just before writing.
void check_outputs(const std::vector<std::pair<std::string, std::string>> &option_paths);

// Write every file or none: check_outputs(), then each text goes to a temporary file in its target
// folder (".NAME.tmpXXXXXX", the mode a new file would get), and only once all of them are written
// and synced are they renamed over their targets. If a rename fails, the targets already replaced
// get their old contents back (kept as hard links until then) or are removed if they were new.
// Throws BuildError naming the path that cannot be written; temporaries are removed.
void write_files_atomically(const std::vector<OutputFile> &files);
void write_files_atomically(const std::vector<std::pair<std::string, std::string>> &files);

}    // namespace CementBuild

#endif
