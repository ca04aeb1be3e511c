#!/usr/bin/env python3
"""RAM of the control task (nsnt_control_task_t) on the TMS320F28335, per trailer cap N.

The C28x addresses 16-bit words: CHAR_BIT is 16 and sizeof counts words, so a
host sizeof in 8-bit bytes cannot be halved blindly (an enum is 1 word there
and 4 bytes here; int is 16 bits there). This script lays the struct out
itself: clang reads firmware/include/nsnt/control_task.h built with
-DNSNT_MAX_TRAILERS=N and dumps its declarations (JSON AST); every member is
sized and aligned by the C28x compiler's rules (TI SPRU514, "Data Types":
16-bit types on 16-bit boundaries, 32 bits or larger on 32-bit boundaries):

  int16_t, uint16_t, int, char, enum      1 word, alignment 1 (the enums here fit 16 bits)
  int32_t, uint32_t, float, pointer       2 words, alignment 2
  int64_t, uint64_t                       4 words, alignment 2

a struct aligned to its strictest member and padded to a multiple of it. The
same walk with the host's rules must give the host compiler's sizeof, which
the script checks first (a wrong walk fails, it does not print a table).

  .venv/bin/python bench/task_ram_f28335.py [N ...]     (default: 1 3 20 50 64)
"""

import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
INCLUDE = ROOT / "firmware" / "include"

# (size, alignment) per scalar type name, in each target's addressable units.
C28X = {"int16_t": (1, 1), "uint16_t": (1, 1), "short": (1, 1), "unsigned short": (1, 1), "int": (1, 1),
        "unsigned int": (1, 1), "char": (1, 1), "int32_t": (2, 2), "uint32_t": (2, 2), "long": (2, 2),
        "unsigned long": (2, 2), "float": (2, 2), "int64_t": (4, 2), "uint64_t": (4, 2), "enum": (1, 1),
        "pointer": (2, 2)}
HOST = {"int16_t": (2, 2), "uint16_t": (2, 2), "short": (2, 2), "unsigned short": (2, 2), "int": (4, 4),
        "unsigned int": (4, 4), "char": (1, 1), "int32_t": (4, 4), "uint32_t": (4, 4), "long": (8, 8),
        "unsigned long": (8, 8), "float": (4, 4), "int64_t": (8, 8), "uint64_t": (8, 8), "enum": (4, 4),
        "pointer": (8, 8)}


def clang():
    """Returns a clang executable, or exits naming what is missing."""
    for name in ("clang-16", "clang"):
        if shutil.which(name):
            return name
    sys.exit("task_ram_f28335: needs clang (clang-16) for the declarations' AST")


class Layout:
    """The declarations of control_task.h: records, typedefs and enums from clang's JSON AST."""

    def __init__(self, ast):
        self.records, self.typedefs, self.enums = {}, {}, set()
        for node in ast.get("inner", []):
            kind = node.get("kind")
            if kind == "RecordDecl" and node.get("completeDefinition"):
                self.records[node["id"]] = [f for f in node.get("inner", []) if f.get("kind") == "FieldDecl"]
            elif kind == "EnumDecl":
                self.enums.add(node["id"])
            elif kind == "TypedefDecl":
                self.typedefs[node["name"]] = node
        self.task = self.typedefs["nsnt_control_task_t"]

    def typedef_target(self, name):
        """Returns ('record', id), ('enum', None) or ('type', qualType) for a typedef name."""
        node = self.typedefs[name]
        for inner in node.get("inner", []):
            owned = inner.get("ownedTagDecl") or inner.get("decl")
            if owned is not None:
                if owned.get("kind") == "EnumDecl" or owned["id"] in self.enums:
                    return ("enum", None)
                if owned["id"] in self.records:
                    return ("record", owned["id"])
        return ("type", node["type"]["qualType"])

    def size_of_type(self, qual, rules):
        """Returns (size, alignment) of a type written as qual, under rules."""
        qual = qual.replace("const ", "").replace("volatile ", "").strip()
        dims = [int(d) for d in re.findall(r"\[(\d+)\]", qual)]
        base = re.sub(r"\s*\[\d+\]", "", qual).strip()
        if "*" in base:
            size, align = rules["pointer"]
        elif base in rules:
            size, align = rules[base]
        elif base.startswith("enum "):
            size, align = rules["enum"]
        elif base in self.typedefs:
            kind, target = self.typedef_target(base)
            if kind == "record":
                size, align = self.size_of_record(target, rules)
            elif kind == "enum":
                size, align = rules["enum"]
            else:
                size, align = self.size_of_type(target, rules)
        else:
            raise ValueError(f"no size for type '{qual}'")
        for d in dims:
            size *= d
        return size, align

    def size_of_record(self, record_id, rules):
        """Returns (size, alignment) of a struct: members in order, each at its alignment."""
        offset, align = 0, 1
        for field in self.records[record_id]:
            size, a = self.size_of_type(field["type"]["qualType"], rules)
            offset = (offset + a - 1) // a * a + size
            align = max(align, a)
        return (offset + align - 1) // align * align, align

    def task_size(self, rules):
        """Returns sizeof(nsnt_control_task_t) under rules."""
        kind, target = self.typedef_target("nsnt_control_task_t")
        return self.size_of_record(target, rules)[0]


def host_sizeof(n, tmp):
    """Returns the host compiler's sizeof(nsnt_control_task_t) at cap n [bytes]."""
    src = Path(tmp) / "sizeof.c"
    exe = Path(tmp) / "sizeof"
    src.write_text('#include <stdio.h>\n#include "nsnt/control_task.h"\n'
                   'int main(void) { printf("%zu\\n", sizeof(nsnt_control_task_t)); return 0; }\n')
    subprocess.run([os.environ.get("CC", "cc"), f"-I{INCLUDE}", f"-DNSNT_MAX_TRAILERS={n}", str(src), "-o", str(exe)],
                   check=True)
    return int(subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout)


def layout_at(n, tmp):
    """Returns the Layout of control_task.h at cap n."""
    src = Path(tmp) / "task.c"
    src.write_text('#include "nsnt/control_task.h"\n')
    done = subprocess.run([clang(), "-fsyntax-only", f"-I{INCLUDE}", f"-DNSNT_MAX_TRAILERS={n}", "-Xclang",
                           "-ast-dump=json", str(src)], check=True, capture_output=True, text=True)
    return Layout(json.loads(done.stdout))


def main():
    if any(a in ("-h", "--help") for a in sys.argv[1:]):
        print(__doc__)
        return
    try:
        caps = [int(a) for a in sys.argv[1:]] or [1, 3, 20, 50, 64]
    except ValueError:
        sys.exit(f"task_ram_f28335: the caps N must be whole numbers, got {sys.argv[1:]}")
    if any(n < 1 for n in caps):
        sys.exit("task_ram_f28335: every cap N must be >= 1")
    print("| NSNT_MAX_TRAILERS | host sizeof [bytes] | F28335 [16-bit words] | F28335 [KiB] | of the 34 Ki-word RAM (L0-L7 + M0/M1) |")
    print("|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for n in caps:
            layout = layout_at(n, tmp)
            host = host_sizeof(n, tmp)
            walked = layout.task_size(HOST)
            if walked != host:
                sys.exit(f"task_ram_f28335: the walk gives {walked} bytes on the host at N = {n}, the compiler "
                         f"{host}: the layout rules miss something, no table")
            words = layout.task_size(C28X)
            print(f"| {n} | {host} | {words} | {words * 2 / 1024:.2f} | {100.0 * words / (34 * 1024):.1f} % |")


if __name__ == "__main__":
    main()
