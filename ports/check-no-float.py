#!/usr/bin/env python3
"""Checks that a fixed-point step pulls in no floating-point routine.

Usage: check-no-float.py OBJDUMP ELF          (check, thumbv6m firmware)
       check-no-float.py --sizes OBJDUMP ELF  (report code sizes only)

Disassembles ELF (the Cortex-M firmware, best built for thumbv6m-none-eabi,
which has no FPU: every float operation is a call), walks the call graph
from each `swirl_step_*` symbol over direct branches (`bl`, `b`, `b.w`,
`blx <label>`), and reports every reachable soft-float or libm routine.

Fails (exit 1) if a fixed-point step (`swirl_step_i16f48`,
`swirl_step_i32f32`) reaches one, if any reachable function makes an
indirect call (which the walk could not follow), or if the positive
controls `swirl_step_f32` and `swirl_step_f64` reach none (the check would
then be blind).

Also reports the bytes of code reachable from each `swirl_step_*` (the step)
and `swirl_scene_*` (set-up, 2000 steps and the digest: what an embedder of
one scalar links), counting each function from its start to the next one.
"""

import bisect
import re
import subprocess
import sys

FIXED = ["swirl_step_i16f48", "swirl_step_i32f32"]
FLOAT = ["swirl_step_f32", "swirl_step_f64"]
SCENES = ["swirl_scene_f32", "swirl_scene_f64", "swirl_scene_i16f48", "swirl_scene_i32f32"]

# Soft-float ABI routines (ARM RTABI and libgcc names), compiler-builtins'
# float module and libm.
SOFT_FLOAT = re.compile(
    r"__aeabi_(?:[fd][a-z0-9]+|[iul]+2[fd])\b"
    r"|__(?:add|sub|mul|div|neg|cmp|eq|ne|lt|le|gt|ge|unord)[sdt]f[23]\b"
    r"|__(?:float|fix|extend|trunc)\w*[sdt]f\d?\b"
    r"|compiler_builtins::float|\blibm::"
)
HEADER = re.compile(r"^([0-9a-f]+) <(.+)>:$")
BRANCH = re.compile(r"^\s*[0-9a-f]+:\s+(bl|blx|b|b\.w|b\.n|b[a-z]{2}(?:\.[wn])?|cbn?z)\s+(?:r\d+,\s*)?0x([0-9a-f]+)\b")
INDIRECT = re.compile(r"^\s*[0-9a-f]+:\s+blx\s+r\d+")
INSTRUCTION = re.compile(r"^\s*[0-9a-f]+:\s+\S")
CONDITIONAL = re.compile(r"^(?:cbn?z|b(?!lx?$)[a-z]{2}(?:\.[wn])?)$")


def disassemble(objdump, elf):
    out = subprocess.run(
        [objdump, "-d", "-C", "--no-show-raw-insn", elf],
        check=True, capture_output=True, text=True,
    ).stdout
    starts, names, calls, indirect = [], [], {}, set()
    current = None
    # A conditional branch counts once an instruction follows it in its
    # function: as a function's last instruction it would fall through
    # into the next function, so it is padding decoded as code (the 2 bytes
    # after a tail call `b.w`, before a 4-byte aligned start).
    held = None
    for line in out.splitlines():
        h = HEADER.match(line)
        if h:
            current, held = h.group(2), None
            starts.append(int(h.group(1), 16))
            names.append(current)
            calls.setdefault(current, set())
            continue
        if current is None or not INSTRUCTION.match(line):
            continue
        if held is not None:
            calls[current].add(held)
            held = None
        b = BRANCH.match(line)
        if b and CONDITIONAL.match(b.group(1)):
            held = int(b.group(2), 16)
        elif b:
            calls[current].add(int(b.group(2), 16))
        elif INDIRECT.match(line):
            indirect.add(current)
    order = sorted(range(len(starts)), key=lambda i: starts[i])
    starts = [starts[i] for i in order]
    names = [names[i] for i in order]
    sizes = {n: b - a for n, a, b in zip(names, starts, starts[1:])}
    graph = {}
    for fn, targets in calls.items():
        graph[fn] = set()
        for t in targets:
            i = bisect.bisect_right(starts, t) - 1
            if i >= 0 and names[i] != fn:
                graph[fn].add(names[i])
    return graph, indirect, sizes


def reachable(graph, root):
    seen, todo = set(), [root]
    while todo:
        fn = todo.pop()
        if fn in seen:
            continue
        seen.add(fn)
        todo.extend(graph.get(fn, ()))
    return seen


def main():
    args = sys.argv[1:]
    sizes_only = args[:1] == ["--sizes"]
    if sizes_only:
        args = args[1:]
    if len(args) != 2:
        sys.exit(__doc__)
    graph, indirect, sizes = disassemble(args[0], args[1])
    for root in FIXED + FLOAT + SCENES:
        if root in graph:
            fns = reachable(graph, root)
            print(f"{root}: {sum(sizes.get(f, 0) for f in fns)} bytes of code in {len(fns)} functions")
    if sizes_only:
        return
    ok = True
    for root in FIXED + FLOAT:
        if root not in graph:
            print(f"{root}: symbol not found")
            ok = False
            continue
        fns = reachable(graph, root)
        floats = sorted(f for f in fns if SOFT_FLOAT.search(f))
        blind = sorted(fns & indirect)
        print(f"{root}: {len(fns)} functions reachable, {len(floats)} soft-float/libm")
        for f in floats[:8]:
            print(f"    {f}")
        if blind:
            print(f"    indirect calls in: {', '.join(blind)}")
            ok = False
        if root in FIXED and floats:
            ok = False
        if root in FLOAT and not floats:
            print("    positive control found no float routine: the check is blind")
            ok = False
    print("no-float check:", "ok" if ok else "FAILED")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
