#!/usr/bin/env python3
"""A restart file whose pair-style settings are damaged (the word count set to 2^31 - 1)
is refused with an error naming the field, not read into a huge allocation. The
settings' first word, `hooke` (length 5), locates the count in the file.

usage: restart_damaged.py PENDULAR_LMP REFUSE_DIR WORKDIR"""
import os
import struct
import subprocess
import sys

lmp, refuse, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
good, bad = os.path.join(work, "good.restart"), os.path.join(work, "bad.restart")


def run(inp, path):
    return subprocess.run([lmp, "-in", os.path.join(refuse, inp), "-var", "dir", refuse, "-var", "file", path,
                           "-log", "none", "-echo", "none"], capture_output=True, text=True, timeout=120)


w = run("restart_write.in", good)
if w.returncode != 0:
    sys.exit("writing the restart failed:\n" + w.stdout[-2000:] + w.stderr[-2000:])
data = bytearray(open(good, "rb").read())
at = data.find(struct.pack("<i", 5) + b"hooke")
if at < 4:
    sys.exit("FAIL: the settings' first word not found in the restart file")
n = struct.unpack_from("<i", data, at - 4)[0]
ok = run("restart_read.in", good)
print(("ok   " if ok.returncode == 0 else "FAIL ") + "the intact file (%d settings words) is read" % n)
struct.pack_into("<i", data, at - 4, 2**31 - 1)
open(bad, "wb").write(data)
r = run("restart_read.in", bad)
msg = [l for l in (r.stdout + r.stderr).splitlines() if "ERROR" in l]
refused = r.returncode != 0 and any("settings word count = 2147483647" in l for l in msg)
print(("ok   " if refused else "FAIL ") + "the damaged file is refused: %s" % (msg[0] if msg else "(no error)"))
sys.exit(0 if ok.returncode == 0 and refused else 1)
