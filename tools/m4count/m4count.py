#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Count the instructions a Cortex-M4F executes in gyrowec's runtime calls.

Runs tools/m4count/m4_bench.c's bare-metal image (built by build.sh) under
Unicorn (Debian: python3-unicorn; capstone: python3-capstone) and counts the
instructions executed between gw_m4_begin(region) and gw_m4_end(region),
less the markers' own cost (region 0). Counts are deterministic: the same
image gives the same numbers on any host, so CI holds them against budgets.

Cycle estimate (a model, not a measurement): Cortex-M4 TRM timings per
instruction class: ALU, MUL, VFP add/mul/cvt/mov 1; MLA/MLS 2; SDIV/UDIV 7
(2-12); load/store 2, 1 when it follows another load/store (pipelined);
LDM/STM/PUSH/POP 1+N; VMLA/VFMA family 3; VDIV/VSQRT 14; a taken branch
1+P with P = 2 (pipeline refill 1-3); IT 1. Column "5 WS ub" adds 5 cycles to
every taken branch and every PC-relative literal load: flash at 168 MHz with
5 wait states and an ART cache that misses every time, an upper bound (a
loop that fits the 1 KiB ART cache runs near the 0 WS figure). Not modelled:
bus contention, the FPU's lazy stacking, interrupts.

Usage: m4count.py ELF [--budgets FILE] [--top N] [--json OUT]
"""
import argparse
import bisect
import json
import os
import subprocess
import sys

from capstone import CS_ARCH_ARM, CS_MODE_MCLASS, CS_MODE_THUMB, Cs
from unicorn import UC_ARCH_ARM, UC_HOOK_BLOCK, UC_HOOK_CODE, UC_HOOK_INTR, UC_MODE_MCLASS, UC_MODE_THUMB, Uc, UcError
from unicorn.arm_const import UC_ARM_REG_R0, UC_ARM_REG_SP, UC_CPU_ARM_CORTEX_M4

REGIONS = {
    0: "markers (subtracted)",
    1: "gw_sim_step, paper case",
    2: "gw_sim_step at the end stop",
    3: "gw_body_sim_step, fw_body case",
    4: "gw_control_update, tracking",
    5: "gw_sim_step, end stop, saturating",
}
FLASH, FLASH_SIZE = 0x08000000, 1 << 20
RAM, RAM_SIZE = 0x20000000, 128 << 10
SCS, SCS_SIZE = 0xE000E000, 0x1000
REFILL = 2
WS = 5


def tool(name):
    return os.environ.get(name.upper().replace("-", "_") + "_ARM", "arm-none-eabi-" + name)


def symbols(elf):
    out = subprocess.run([tool("nm"), "-S", "-n", "--defined-only", elf], check=True,
                         capture_output=True, text=True).stdout
    funcs = []
    for line in out.splitlines():
        f = line.split()
        if len(f) == 4 and f[2] in "tTwW":
            funcs.append((int(f[0], 16) & ~1, int(f[1], 16), f[3]))
    funcs.sort()
    return funcs


def image(elf, tmp):
    subprocess.run([tool("objcopy"), "-O", "binary", elf, tmp], check=True)
    with open(tmp, "rb") as f:
        return f.read()


def base(m):
    return m.split(".")[0]


LOADS = {"ldr", "ldrb", "ldrh", "ldrsb", "ldrsh", "ldrex", "ldrt", "str", "strb", "strh", "strex", "vldr", "vstr"}
BRANCH = {"b", "bl", "bx", "blx", "cbz", "cbnz", "tbb", "tbh"}
COND = ("eq", "ne", "cs", "hs", "cc", "lo", "mi", "pl", "vs", "vc", "hi", "ls", "ge", "lt", "gt", "le", "al")


def classify(insn, prev_ldst):
    """(cycles when not a taken branch, is load/store, is branch, literal load, writes pc)"""
    m = base(insn.mnemonic)
    ops = insn.op_str
    if m in BRANCH or (m.startswith("b") and m[1:] in COND):
        return 1, False, True, False, False
    if m in ("pop", "ldm", "ldmia", "ldmdb") and "pc" in ops:
        n = ops.count(",") + 1
        return 1 + n, True, True, False, True
    if m in ("push", "pop", "ldm", "ldmia", "ldmdb", "stm", "stmia", "stmdb", "vpush", "vpop", "vldmia", "vstmia",
             "vldmdb", "vstmdb", "vldm", "vstm"):
        n = ops.count(",") + 1
        if "-" in ops:  # a register range d8-d15
            n = 8
        return 1 + n, True, False, False, False
    if m in ("ldrd", "strd"):
        return 3, True, False, False, False
    if m in LOADS:
        lit = "pc" in ops
        return (1 if prev_ldst else 2), True, False, lit, False
    if m in ("mla", "mls"):
        return 2, False, False, False, False
    if m in ("sdiv", "udiv"):
        return 7, False, False, False, False
    if m in ("vmla", "vmls", "vnmla", "vnmls", "vfma", "vfms", "vfnma", "vfnms"):
        return 3, False, False, False, False
    if m in ("vdiv", "vsqrt"):
        return 14, False, False, False, False
    if "pc" in ops.split(",")[0] and m in ("mov", "add"):
        return 1, False, True, False, True
    return 1, False, False, False, False


class Counter:
    def __init__(self, elf, top):
        self.funcs = symbols(elf)
        self.starts = [f[0] for f in self.funcs]
        self.addr = {f[2]: f[0] for f in self.funcs}
        for need in ("gw_m4_begin", "gw_m4_end", "gw_m4_exit"):
            if need not in self.addr:
                sys.exit(f"m4count: {elf} has no symbol {need}")
        self.blocks = {}
        self.cs = Cs(CS_ARCH_ARM, CS_MODE_THUMB | CS_MODE_MCLASS)
        self.region = None
        self.samples = {r: [] for r in REGIONS}
        self.prof = {r: {} for r in REGIONS}
        self.bprof = {}  # instructions per basic block of one region (--blocks)
        self.block_region = 1
        self.last = None
        self.exit_code = None
        self.top = top
        tmp = elf + ".bin"
        self.img = image(elf, tmp)
        os.unlink(tmp)

    def func_of(self, a):
        i = bisect.bisect_right(self.starts, a) - 1
        if i >= 0 and a < self.funcs[i][0] + max(self.funcs[i][1], 2):
            return self.funcs[i][2]
        return "?"

    def block_info(self, uc, addr, size):
        info = self.blocks.get(addr)
        if info is None:
            code = bytes(uc.mem_read(addr, size))
            n = cyc = lit = 0
            prev = False
            br = False
            for insn in self.cs.disasm(code, addr):
                c, ldst, isbr, islit, _ = classify(insn, prev)
                prev = ldst
                n += 1
                cyc += c
                lit += islit
                br = isbr
            info = (n, cyc, lit, br, addr + size, self.func_of(addr))
            self.blocks[addr] = info
        return info

    def on_block(self, uc, addr, size, _):
        if self.region is None:
            self.last = None
            return
        n, cyc, lit, br, end, fn = self.block_info(uc, addr, size)
        if self.last is not None and self.last[3] and addr != self.last[4]:
            self.acc[1] += REFILL
            self.acc[2] += REFILL + WS
        self.acc[0] += n
        self.acc[1] += cyc
        self.acc[2] += cyc + WS * lit
        self.fn[fn] = self.fn.get(fn, 0) + n
        if self.region == self.block_region:
            self.bprof[addr] = self.bprof.get(addr, 0) + n
        self.last = (n, cyc, lit, br, end)

    def on_marker(self, uc, addr, size, _):
        r = uc.reg_read(UC_ARM_REG_R0)
        if addr == self.addr["gw_m4_begin"]:
            self.region = r
            self.acc = [0, 0, 0]
            self.fn = {}
            self.last = None
        elif addr == self.addr["gw_m4_end"] and self.region is not None:
            if r != self.region:
                sys.exit(f"m4count: end of region {r} inside region {self.region}")
            if self.last is not None and self.last[3]:  # the call into gw_m4_end
                self.acc[1] += REFILL
                self.acc[2] += REFILL + WS
            self.samples.setdefault(r, []).append(tuple(self.acc))
            p = self.prof.setdefault(r, {})
            for k, v in self.fn.items():
                p[k] = p.get(k, 0) + v
            self.region = None
        elif addr == self.addr["gw_m4_exit"]:
            self.exit_code = r
            uc.emu_stop()

    def run(self):
        uc = Uc(UC_ARCH_ARM, UC_MODE_THUMB | UC_MODE_MCLASS)
        uc.ctl_set_cpu_model(UC_CPU_ARM_CORTEX_M4)
        uc.mem_map(FLASH, FLASH_SIZE)
        uc.mem_map(RAM, RAM_SIZE)
        uc.mem_map(SCS, SCS_SIZE)
        uc.mem_write(FLASH, self.img)
        sp = int.from_bytes(self.img[0:4], "little")
        pc = int.from_bytes(self.img[4:8], "little")
        uc.reg_write(UC_ARM_REG_SP, sp)
        uc.hook_add(UC_HOOK_BLOCK, self.on_block)
        for name in ("gw_m4_begin", "gw_m4_end", "gw_m4_exit"):
            a = self.addr[name]
            uc.hook_add(UC_HOOK_CODE, self.on_marker, begin=a, end=a)
        uc.hook_add(UC_HOOK_INTR, lambda u, i, d: u.emu_stop())
        try:
            uc.emu_start(pc | 1, FLASH + FLASH_SIZE, count=400_000_000)
        except UcError as e:
            sys.exit(f"m4count: emulation failed: {e}")
        if self.exit_code != 0:
            sys.exit(f"m4count: the image's main returned {self.exit_code} (see m4_bench.c)")


def stats(samples, overhead):
    ins = [s[0] - overhead[0] for s in samples]
    c0 = [s[1] - overhead[1] for s in samples]
    c5 = [s[2] - overhead[2] for s in samples]
    n = len(ins)
    return {"samples": n, "mean": sum(ins) / n, "min": min(ins), "max": max(ins),
            "cycles0_mean": sum(c0) / n, "cycles5_mean": sum(c5) / n, "cycles0_max": max(c0),
            "cycles5_max": max(c5)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("elf")
    ap.add_argument("--budgets", help="file of 'key value' lines: R.mean, R.max (instructions), stop_ratio, "
                    "stop_sat_ratio")
    ap.add_argument("--top", type=int, default=6, help="functions listed per region (default 6)")
    ap.add_argument("--json", help="write the figures to this file")
    ap.add_argument("--blocks", type=int, default=0,
                    help="also list the N hottest basic blocks of a region with their source lines (default 0)")
    ap.add_argument("--blocks-region", type=int, default=1, help="the region --blocks lists (default 1)")
    a = ap.parse_args()
    c = Counter(a.elf, a.top)
    c.block_region = a.blocks_region
    c.run()
    z = c.samples[0]
    overhead = tuple(min(s[i] for s in z) for i in range(3))
    res = {}
    print(f"{'call':34s} {'n':>4s} {'mean':>8s} {'min':>7s} {'max':>7s} {'cyc 0WS':>8s} {'cyc 5WS ub':>10s}"
          f" {'max cyc 0WS':>11s}")
    for r in sorted(REGIONS):
        if r == 0 or not c.samples.get(r):
            continue
        s = stats(c.samples[r], overhead)
        res[r] = s
        print(f"{REGIONS[r]:34s} {s['samples']:4d} {s['mean']:8.0f} {s['min']:7d} {s['max']:7d}"
              f" {s['cycles0_mean']:8.0f} {s['cycles5_mean']:10.0f} {s['cycles0_max']:11d}")
    for r in sorted(res):
        tot = sum(c.prof[r].values())
        tops = sorted(c.prof[r].items(), key=lambda kv: -kv[1])[:a.top]
        print(f"  {REGIONS[r]}: " + ", ".join(f"{k} {100 * v / tot:.0f} %" for k, v in tops))
    if a.blocks and c.bprof:
        n1 = max(len(c.samples.get(a.blocks_region, [])), 1)
        hot = sorted(c.bprof.items(), key=lambda kv: -kv[1])[:a.blocks]
        lines = {}
        try:
            out = subprocess.run([tool("addr2line"), "-e", a.elf] + [hex(k) for k, _ in hot],
                                 capture_output=True, text=True, check=True).stdout.splitlines()
            lines = {k: os.path.basename(l.split()[0]) if l.split() else "" for (k, _), l in zip(hot, out)}
        except (OSError, subprocess.CalledProcessError):
            pass
        print(f"  hottest blocks of {REGIONS[a.blocks_region]} (instructions per call):")
        for k, v in hot:
            print(f"    {k:#010x} {v / n1:7.1f}  {c.blocks[k][5]:24s} {lines.get(k, '')}")
    ratio = None
    if 1 in res and 2 in res:
        ratio = res[2]["max"] / res[1]["mean"]
        print(f"worst end-stop step / normal step: {ratio:.1f}x ({res[2]['max']} / {res[1]['mean']:.0f} instructions)")
    sat_ratio = None
    if 1 in res and 5 in res:
        sat_ratio = res[5]["max"] / res[1]["mean"]
        print(f"worst saturating end-stop step / normal step: {sat_ratio:.1f}x ({res[5]['max']} /"
              f" {res[1]['mean']:.0f} instructions)")
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"regions": {REGIONS[r]: s for r, s in res.items()}, "stop_ratio": ratio,
                   "stop_sat_ratio": sat_ratio}, f, indent=1)
    if a.budgets:
        bad = 0
        with open(a.budgets) as f:
            for line in f:
                line = line.split("#")[0].split()
                if not line:
                    continue
                key, lim = line[0], float(line[1])
                if key == "stop_ratio":
                    val = ratio
                elif key == "stop_sat_ratio":
                    val = sat_ratio
                else:
                    reg, what = key.split(".")
                    val = res.get(int(reg), {}).get(what)
                if val is None:
                    print(f"m4count: budget {key}: no such figure", file=sys.stderr)
                    bad = 1
                elif val > lim:
                    print(f"m4count: over budget: {key} = {val:.1f} > {lim:g}", file=sys.stderr)
                    bad = 1
                else:
                    print(f"budget {key}: {val:.1f} <= {lim:g}")
        sys.exit(bad)


if __name__ == "__main__":
    main()
