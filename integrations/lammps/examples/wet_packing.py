#!/usr/bin/env python3
"""Runs wet_packing.in from Python (Debian's python3-lammps) with the pair style
pendular registered through ctypes, then reads the bridge count and the liquid.

usage: /usr/bin/python3 wet_packing.py LIBPENDULAR_LAMMPS_SO [STEPS]
  (the library is build/dev/integrations/lammps/libpendular_lammps.so)"""
import ctypes
import os
import sys

from lammps import lammps

lib_path = sys.argv[1]
steps = sys.argv[2] if len(sys.argv) > 2 else "2000"
lmp = lammps(cmdargs=["-log", "none", "-screen", "none",
                      "-var", "steps", steps, "-var", "every", steps])
style = ctypes.CDLL(os.path.abspath(lib_path))
style.pendular_lammps_register.argtypes = [ctypes.c_void_p]
style.pendular_lammps_register(lmp.lmp)
lmp.file(os.path.join(os.path.dirname(os.path.abspath(__file__)), "wet_packing.in"))
wet = [lmp.extract_compute("wet", 0, 1)[k] for k in range(6)]  # global vector of compute pair
print("spheres %d, bridges %d, contacts %d, formed %d, ruptured %d, liquid %.17g m^3"
      % (lmp.get_natoms(), wet[0], wet[3], wet[4], wet[5], wet[1] + wet[2]))
lmp.close()
