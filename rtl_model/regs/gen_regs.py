#!/usr/bin/env python3
"""Generate every view of the RG-1 register map from rtl_model/regs/rg1_regs.json.

The JSON file is the single source of truth. This script writes:
  <out>/rg1/regs.h         driver header: addresses, fields, enums, counters (C++17)
  <out>/rg1/regs_limits.h  the "max" rules of fields and the "min" and "max" rules of whole registers as
                           constants (sim/input/limits.h and the driver use them)
  <out>/rg1/regs_table.cpp the chip's decode table (rtl_model/regs/reg_info.h types)
  <out>/rg1_regs_pkg.sv    SystemVerilog package with the same addresses and fields
  <out>/registers.md       the Markdown reference (checked in as docs/registers.md)

`--check FILE` compares the generated Markdown with FILE and fails when they differ, so a
test catches a spec edit that was not regenerated into the checked-in docs.
Standard library only: a minimal Debian with python3 can run it.
"""
import argparse
import json
import os
import sys

GENERATED = "Generated from rtl_model/regs/rg1_regs.json by rtl_model/regs/gen_regs.py; do not edit."
ACCESS = {"ro": "kRO", "wo": "kWO", "rw": "kRW", "rw1c": "kRW1C"}
RULE_KINDS = {"nonzero": "kNonZero", "min": "kMin", "max": "kMax", "align": "kAlign", "placed": "kPlaced"}
# Rules on the stream of writes, not on one value: the chip cannot drop a write for them, the
# validator (driver/validator.h) and rg1 dump check them. "placed:ARRAY": a value N needs
# ARRAY[0] .. ARRAY[N-1] each written since reset.
STREAM_RULES = {"placed"}


class SpecError(Exception):
    pass


def parse_bits(bits):
    """'7:5' -> (shift 5, width 3); '4' -> (4, 1)."""
    parts = str(bits).split(":")
    hi = int(parts[0])
    lo = int(parts[1]) if len(parts) > 1 else hi
    if not (0 <= lo <= hi <= 31):
        raise SpecError(f"bad bit range {bits}")
    return lo, hi - lo + 1


def num(s):
    return int(s, 0) if isinstance(s, str) else int(s)


def flatten(spec):
    """Every 32-bit word of the register window, in address order.

    A register with `count` becomes `count` words NAME[i]; the LIGHT array becomes
    LIGHTn_NAME words. Each word keeps a link to its register description.
    """
    words = []

    def add(reg, addr, label, group, index):
        words.append({"addr": addr, "label": label, "reg": reg, "group": group, "index": index})

    for reg in spec["registers"]:
        base = num(reg["offset"])
        count = reg.get("count", 1)
        for i in range(count):
            add(reg, base + 4 * i, reg["name"] if count == 1 else f"{reg['name']}[{i}]", reg["name"], i)
    for arr in spec.get("arrays", []):
        base, stride = num(arr["base"]), num(arr["stride"])
        for n in range(arr["count"]):
            for reg in arr["registers"]:
                off = num(reg["offset"])
                if off + 4 * reg.get("count", 1) > stride:
                    raise SpecError(f"{arr['name']}_{reg['name']} runs past the array stride")
                count = reg.get("count", 1)
                for i in range(count):
                    label = f"{arr['name']}{n}_{reg['name']}" + (f"[{i}]" if count > 1 else "")
                    add(reg, base + n * stride + off + 4 * i, label, f"{arr['name']}_{reg['name']}", n * count + i)
    counters = spec["counters"]
    cbase = num(counters["base"])
    for i, c in enumerate(counters["list"]):
        reg = {"name": "CNT_" + c["name"], "access": "ro", "path": "immediate", "doc": c["doc"],
               "unit": c["unit"]}
        add(reg, cbase + 4 * i, reg["name"], "COUNTER", i)
    words.sort(key=lambda w: w["addr"])
    names = {r["name"] for r in spec["registers"]}
    for r in spec["registers"]:
        for suffix in ("_COUNT", "_RESET"):
            if r["name"] + suffix in names:
                raise SpecError(f"{r['name']}{suffix} is both a register and a generated constant")
    seen = {}
    size = num(spec["windows"][0]["size"])
    for w in words:
        if w["addr"] % 4 or w["addr"] >= size:
            raise SpecError(f"{w['label']}: address 0x{w['addr']:X} unaligned or outside the window")
        if w["addr"] in seen:
            raise SpecError(f"{w['label']} overlaps {seen[w['addr']]} at 0x{w['addr']:X}")
        seen[w["addr"]] = w["label"]
        reg = w["reg"]
        if reg["access"] not in ACCESS:
            raise SpecError(f"{reg['name']}: unknown access {reg['access']}")
        used = 0
        for f in reg.get("fields", []):
            shift, width = parse_bits(f["bits"])
            mask = ((1 << width) - 1) << shift
            if used & mask:
                raise SpecError(f"{reg['name']}.{f['name']} overlaps another field")
            used |= mask
    return words


def field_list(reg):
    out = []
    for f in reg.get("fields", []):
        shift, width = parse_bits(f["bits"])
        out.append((f, shift, width))
    return out


def defined_mask(reg):
    fields = field_list(reg)
    if not fields:
        return 0xFFFFFFFF
    m = 0
    for _, shift, width in fields:
        m |= ((1 << width) - 1) << shift
    return m


def camel(name):
    return "".join(p.capitalize() for p in name.lower().split("_"))


def gen_header(spec, words):
    o = [f"// {GENERATED}", "// The driver's view of the RG-1 register map.", "#pragma once", "",
         "#include <cstdint>", "", "namespace rg1::regs {", ""]
    for w in spec["windows"]:
        o.append(f"constexpr uint32_t {w['name']}_BASE = {w['base']};  // {w['doc']}")
        o.append(f"constexpr uint32_t {w['name']}_SIZE = {w['size']};")
    o += ["", "// A bit field of a register: shift and width, and helpers to pack and unpack it.",
          "struct Field {", "  uint32_t shift;", "  uint32_t width;",
          "  constexpr uint32_t mask() const { return (width == 32 ? 0xFFFFFFFFu : ((1u << width) - 1u)) << shift; }",
          "  constexpr uint32_t get(uint32_t reg) const { return (reg & mask()) >> shift; }",
          "  constexpr uint32_t put(uint32_t value) const { return (value << shift) & mask(); }",
          "};", ""]
    for reg in spec["registers"]:
        count = reg.get("count", 1)
        o.append(f"// {reg['name']} ({reg['access']}, {reg['path']}{', ' + reg['type'] if 'type' in reg else ''}): {reg['doc']}")
        o.append(f"constexpr uint32_t {reg['name']} = {reg['offset']};")
        if count > 1:
            o.append(f"constexpr uint32_t {reg['name']}_COUNT = {count};")
        if "reset" in reg:
            o.append(f"constexpr uint32_t {reg['name']}_RESET = {reg['reset']};")
        emit_fields(o, reg)
    for arr in spec.get("arrays", []):
        o.append(f"// {arr['name']}: {arr['count']} blocks of {arr['stride']} bytes from {arr['base']}.")
        o.append(f"constexpr uint32_t {arr['name']}_BASE = {arr['base']};")
        o.append(f"constexpr uint32_t {arr['name']}_STRIDE = {arr['stride']};")
        o.append(f"constexpr uint32_t {arr['name']}_COUNT = {arr['count']};")
        lname = arr["name"].lower()
        o.append(f"constexpr uint32_t {lname}(uint32_t n, uint32_t reg) {{ return {arr['name']}_BASE + n * {arr['name']}_STRIDE + reg; }}")
        for reg in arr["registers"]:
            o.append(f"// {arr['name']}n_{reg['name']}: {reg['doc']}")
            o.append(f"constexpr uint32_t {arr['name']}_{reg['name']} = {reg['offset']};  // offset in the block")
            emit_fields(o, reg, prefix=f"{arr['name']}_")
    c = spec["counters"]
    o += ["", f"// Performance counters. {c['doc']}", f"constexpr uint32_t COUNTER_BASE = {c['base']};",
          "enum class Counter : uint32_t {"]
    for i, cnt in enumerate(c["list"]):
        o.append(f"  {cnt['name']} = {i},  // {cnt['unit']}: {cnt['doc']}")
    o += ["};", f"constexpr uint32_t COUNTER_COUNT = {len(c['list'])};",
          "constexpr uint32_t counter(Counter c) { return COUNTER_BASE + 4u * static_cast<uint32_t>(c); }",
          "inline const char* counter_name(Counter c) {", "  switch (c) {"]
    for cnt in c["list"]:
        o.append(f"    case Counter::{cnt['name']}: return \"{cnt['name'].lower()}\";")
    o += ["  }", "  return \"?\";", "}", "inline const char* counter_unit(Counter c) {", "  switch (c) {"]
    for cnt in c["list"]:
        o.append(f"    case Counter::{cnt['name']}: return \"{cnt['unit'].lower()}\";")
    o += ["  }", "  return \"?\";", "}", "", "}  // namespace rg1::regs", ""]
    return "\n".join(o)


def emit_fields(o, reg, prefix=""):
    fields = field_list(reg)
    if not fields:
        return
    o.append(f"namespace {(prefix + reg['name']).lower()} {{")
    for f, shift, width in fields:
        o.append(f"constexpr Field {f['name']}{{{shift}, {width}}};{'  // ' + f['doc'] if f['doc'] else ''}")
        if "enum" in f:
            o.append(f"enum class {camel(f['name'])} : uint32_t {{ " +
                     ", ".join(f"{k} = {v}" for k, v in f["enum"].items()) + " };")
    o.append("}")


def gen_limits(spec):
    """Each field's "max" rule as FIELD_MAX and each whole-register "min" and "max" rule as MIN
    and MAX, in the register's namespace: chip limits that the driver and the scene loader check
    before the chip would drop the write. A header of its own, so that only the code that reads
    limits depends on it."""
    o = [f"// {GENERATED}",
         "// The chip's limits: every \"max:FIELD:N\" rule and every whole-register \"min:N\" and \"max:N\" rule",
         "// of the register map.",
         "#pragma once", "", "#include <cstdint>", "", "namespace rg1::regs {"]
    for reg in spec["registers"]:
        for r in reg.get("rules", []):
            parts = r.split(":")
            if parts[0] == "max" and len(parts) == 3:
                o.append(f"namespace {reg['name'].lower()} {{ constexpr uint32_t {parts[1]}_MAX = {num(parts[2])}; }}"
                         f"  // {reg['name']} rule {r}")
            elif parts[0] in ("min", "max") and len(parts) == 2:
                o.append(f"namespace {reg['name'].lower()} {{ constexpr uint32_t {parts[0].upper()} = {num(parts[1])}; }}"
                         f"  // {reg['name']} rule {r}")
    o += ["}  // namespace rg1::regs", ""]
    return "\n".join(o)


def gen_table(spec, words):
    o = [f"// {GENERATED}", "// The chip's decode table: one entry per 32-bit register word.",
         '#include "rtl_model/regs/reg_info.h"', "", "namespace rg1::regs {", "namespace {"]
    for wi, w in enumerate(words):
        reg = w["reg"]
        fs = field_list(reg)
        if fs:
            items = []
            for fi, (f, shift, width) in enumerate(fs):
                valid = 0
                names = "nullptr, 0"
                if "enum" in f:
                    for v in f["enum"].values():
                        valid |= 1 << v
                    # Enum names by value (nullptr where a value is undefined), for dumps.
                    by_value = ["nullptr"] * (max(f["enum"].values()) + 1)
                    for n, v in f["enum"].items():
                        by_value[v] = f'"{n}"'
                    o.append(f"constexpr const char* kEnum{wi}_{fi}[] = {{{', '.join(by_value)}}};")
                    names = f"kEnum{wi}_{fi}, {len(by_value)}"
                items.append(f'{{"{f["name"]}", {shift}, {width}, 0x{valid:X}u, {names}}}')
            o.append(f"constexpr FieldInfo kFields{wi}[] = {{{', '.join(items)}}};")
        rules = []
        for r in reg.get("rules", []):
            parts = r.split(":")
            kind = parts[0]
            if kind not in RULE_KINDS:
                raise SpecError(f"{reg['name']}: unknown rule {r}")
            if kind == "placed":
                arr = [x for x in spec["registers"] if x["name"] == parts[1] and x.get("count", 1) > 1]
                if len(parts) != 2 or not arr:
                    raise SpecError(f"{reg['name']}: rule {r} does not name a register array")
                fld, val = None, num(arr[0]["offset"])
            elif kind == "nonzero":
                fld, val = parts[1], 0
            elif len(parts) == 3:
                fld, val = parts[1], num(parts[2])
            else:
                fld, val = None, num(parts[1])
            shift, width = 0, 32
            if fld:
                match = [x for x in fs if x[0]["name"] == fld]
                if not match:
                    raise SpecError(f"{reg['name']}: rule {r} names an unknown field")
                _, shift, width = match[0]
            rules.append(f"{{RuleKind::{RULE_KINDS[kind]}, {shift}, {width}, {val}u}}")
        if rules:
            o.append(f"constexpr RuleInfo kRules{wi}[] = {{{', '.join(rules)}}};")
    o += ["}  // namespace", "", "const RegInfo kRegTable[] = {"]
    for wi, w in enumerate(words):
        reg = w["reg"]
        fs = field_list(reg)
        fields = f"kFields{wi}, {len(fs)}" if fs else "nullptr, 0"
        nrules = len(reg.get("rules", []))
        rules = f"kRules{wi}, {nrules}" if nrules else "nullptr, 0"
        path = "Path::kFifo" if reg["path"] == "fifo" else "Path::kImmediate"
        is_float = "true" if reg.get("type") == "f32" else "false"
        reset = num(reg.get("reset", "0"))
        o.append(f'    {{0x{w["addr"]:04X}u, "{w["label"]}", Access::{ACCESS[reg["access"]]}, {path}, {is_float}, '
                 f'0x{reset:08X}u, 0x{defined_mask(reg):08X}u, {fields}, {rules}}},')
    o += ["};", f"const uint32_t kRegTableSize = {len(words)};", "", "}  // namespace rg1::regs", ""]
    return "\n".join(o)


def gen_sv(spec, words):
    o = [f"// {GENERATED}", "// RG-1 register map for the RTL units.", "package rg1_regs_pkg;", ""]
    for reg in spec["registers"]:
        o.append(f"  localparam logic [15:0] {reg['name']}_ADDR = 16'h{num(reg['offset']):04X};")
        for f, shift, width in field_list(reg):
            o.append(f"  localparam int unsigned {reg['name']}_{f['name']}_LSB = {shift};")
            o.append(f"  localparam int unsigned {reg['name']}_{f['name']}_WIDTH = {width};")
            if "enum" in f:
                o.append(f"  typedef enum logic [{width - 1}:0] {{")
                items = list(f["enum"].items())
                for k, (name, v) in enumerate(items):
                    o.append(f"    {reg['name']}_{f['name']}_{name} = {width}'d{v}{',' if k + 1 < len(items) else ''}")
                o.append(f"  }} {reg['name'].lower()}_{f['name'].lower()}_e;")
    o += ["", "endpackage", ""]
    return "\n".join(o)


def md_escape(s):
    return s.replace("|", "\\|")


def gen_md(spec, words):
    o = ["# RG-1 register reference", "", f"<!-- {GENERATED} -->", "", spec["doc"], "",
         "## Address windows", "", "| window | base | size | what |", "|---|---|---|---|"]
    for w in spec["windows"]:
        o.append(f"| {w['name']} | `{w['base']}` | `{w['size']}` | {md_escape(w['doc'])} |")
    o += ["", "Access types: " + "; ".join(f"`{k}` {v}" for k, v in spec["access_types"].items()) + ".",
          "Paths: " + "; ".join(f"`{k}` {v}" for k, v in spec["paths"].items()) + ".",
          "Bits outside a register's fields are reserved: written as 0, read as 0.", "",
          "## Registers", "", "| offset | name | access | path | type | reset | description |",
          "|---|---|---|---|---|---|---|"]

    def row(off, name, reg):
        count = reg.get("count", 1)
        name = name if count == 1 else f"{name}[{count}]"
        typ = reg.get("type", "u32")
        o.append(f"| `0x{off:04X}` | {name} | {reg['access']} | {reg['path']} | {typ} | "
                 f"`{reg.get('reset', '0x0')}` | {md_escape(reg['doc'])} |")

    for reg in spec["registers"]:
        row(num(reg["offset"]), reg["name"], reg)
    for arr in spec.get("arrays", []):
        for reg in arr["registers"]:
            row(num(arr["base"]) + num(reg["offset"]), f"{arr['name']}n_{reg['name']}", reg)
        o.append(f"\n{arr['name']}n: {arr['count']} blocks, block n at `{arr['base']} + n * {arr['stride']}`.\n")
    o += ["## Fields", ""]
    for reg in spec["registers"] + [r for a in spec.get("arrays", []) for r in a["registers"]]:
        fs = field_list(reg)
        if not fs:
            continue
        o += [f"### {reg['name']}", "", "| bits | field | values | description |", "|---|---|---|---|"]
        for f, shift, width in fs:
            bits = f"{shift + width - 1}:{shift}" if width > 1 else f"{shift}"
            vals = ", ".join(f"{k}={v}" for k, v in f["enum"].items()) if "enum" in f else ""
            o.append(f"| {bits} | {f['name']} | {vals} | {md_escape(f['doc'])} |")
        value_rules = [r for r in reg.get("rules", []) if r.split(":")[0] not in STREAM_RULES]
        stream_rules = [r for r in reg.get("rules", []) if r.split(":")[0] in STREAM_RULES]
        if value_rules:
            o.append("")
            o.append("Checked on write (a violation counts in BAD_VALUE_COUNT and the write is dropped): " +
                     ", ".join(f"`{r}`" for r in value_rules) + ".")
        if stream_rules:
            o.append("")
            o.append("Checked by the validator (`rg1 render --validate`, marked by `rg1 dump`) against the writes "
                     "before it: " + ", ".join(f"`{r}`" for r in stream_rules) +
                     " (`placed:ARRAY`: a value N needs ARRAY[0] .. ARRAY[N-1] each written since reset).")
        o.append("")
    c = spec["counters"]
    o += ["## Performance counters", "", md_escape(c["doc"]), "", "| offset | name | unit | counts |", "|---|---|---|---|"]
    for i, cnt in enumerate(c["list"]):
        o.append(f"| `0x{num(c['base']) + 4 * i:04X}` | CNT_{cnt['name']} | {cnt['unit'].lower()} | {md_escape(cnt['doc'])} |")
    o.append("")
    return "\n".join(o)


def write_if_changed(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    if os.path.exists(path) and open(path, encoding="utf-8").read() == text:
        return
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("spec")
    ap.add_argument("--out", help="output folder")
    ap.add_argument("--check", help="fail if the generated Markdown differs from this file")
    args = ap.parse_args()
    try:
        with open(args.spec, encoding="utf-8") as f:
            spec = json.load(f)
        words = flatten(spec)
        outputs = {"rg1/regs.h": gen_header(spec, words), "rg1/regs_table.cpp": gen_table(spec, words), "rg1/regs_limits.h": gen_limits(spec),
                   "rg1_regs_pkg.sv": gen_sv(spec, words), "registers.md": gen_md(spec, words)}
    except (SpecError, KeyError, ValueError) as e:
        print(f"{args.spec}: error: {e}", file=sys.stderr)
        return 1
    if args.out:
        for rel, text in outputs.items():
            write_if_changed(os.path.join(args.out, rel), text)
    if args.check:
        have = open(args.check, encoding="utf-8").read() if os.path.exists(args.check) else ""
        if have != outputs["registers.md"]:
            print(f"{args.check} is out of date with {args.spec}; regenerate it with:\n"
                  f"  python3 rtl_model/regs/gen_regs.py {args.spec} --out build/gen && "
                  f"cp build/gen/registers.md {args.check}", file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
