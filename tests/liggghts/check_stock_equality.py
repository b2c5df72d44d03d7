#!/usr/bin/env python3
"""Runs an input with stock `liggghts` and a (possibly different) input with `pcdd-liggghts`
and requires identical thermo output, line by line (text comparison of every thermo row).

usage: check_stock_equality.py STOCK_EXE PCDD_EXE STOCK_INPUT WORKDIR [PCDD_INPUT] [var=value ...]"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import liggghts_run as lr
from pcdd.cli import positional  # noqa: E402 (python/ is on the path through liggghts_run)


def main():
    stock_exe, pcdd_exe, stock_input, workdir, rest = positional(
        __doc__, "STOCK_EXE", "PCDD_EXE", "STOCK_INPUT", "WORKDIR", "[PCDD_INPUT] [VAR=VALUE]...")
    variables = dict(a.split("=", 1) for a in rest if "=" in a)
    others = [a for a in rest if "=" not in a]
    pcdd_input = others[0] if others else stock_input
    lr.run(stock_exe, stock_input, os.path.join(workdir, "stock"), variables)
    lr.run(pcdd_exe, pcdd_input, os.path.join(workdir, "pcdd"), variables)
    stock = lr.thermo_blocks(os.path.join(workdir, "stock", "log.liggghts"))
    pcdd = lr.thermo_blocks(os.path.join(workdir, "pcdd", "log.liggghts"))
    rows = sum(len(r) for _, r in stock)
    if rows < 10:
        lr.fail(f"stock run produced only {rows} thermo rows")
    if len(stock) != len(pcdd):
        lr.fail(f"{len(stock)} thermo blocks from stock liggghts, {len(pcdd)} from pcdd-liggghts")
    for b, ((hs, rs), (hp, rp)) in enumerate(zip(stock, pcdd)):
        if hs != hp or len(rs) != len(rp):
            lr.fail(f"thermo block {b}: headers or row counts differ")
        for a, c in zip(rs, rp):
            if a.split() != c.split():
                lr.fail(f"thermo block {b} differs:\n  stock: {a}\n  pcdd:  {c}")
    print(f"PASS: {len(stock)} thermo blocks, {rows} rows identical "
          f"(last: {stock[-1][1][-1].strip()})")


if __name__ == "__main__":
    main()
