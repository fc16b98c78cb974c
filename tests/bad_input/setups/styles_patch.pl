#!/usr/bin/perl
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# styles_patch.pl FILE OLD NEW [last]: overwrite the first (or, with 'last', the last) 8-byte
# double equal to OLD in FILE (a restart file) with NEW (a number, nan, inf or -inf), to make the
# corrupt restart files of styles.cases from a script (shell perl ...).
use strict;
use warnings;
my ($file, $old, $new, $which) = @ARGV;
die "usage: styles_patch.pl FILE OLD NEW [last]\n" unless defined $new;
sub num {
  my $s = shift;
  return 9**9**9 if $s eq 'inf';
  return -9**9**9 if $s eq '-inf';
  return -sin(9**9**9) if $s eq 'nan';
  return $s + 0;
}
open(my $fh, '+<:raw', $file) or die "styles_patch.pl: cannot open $file: $!\n";
my $data = do { local $/; <$fh> };
my $from = pack('d', num($old));
my $to = pack('d', num($new));
my $at = (defined $which && $which eq 'last') ? rindex($data, $from) : index($data, $from);
die "styles_patch.pl: $old not found in $file\n" if $at < 0;
seek($fh, $at, 0);
print $fh $to;
close($fh);
