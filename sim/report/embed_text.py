#!/usr/bin/env python3
"""Writes a C++ source that holds a text file as a byte array (the HTML report's Chart.js).

Usage: embed_text.py INPUT OUTPUT.cpp NAMESPACE SYMBOL VERSION
The array is `extern const unsigned char SYMBOL[]` with `SYMBOL_size` bytes (no terminator) and
`SYMBOL_version`, the pinned release. A text that an HTML <script> element cannot hold as is
("</script" inside it) is refused, since the report inlines it.
"""
import sys


def main():
    src, out, ns, sym, version = sys.argv[1:6]
    data = open(src, "rb").read()
    if b"</script" in data.lower():
        sys.exit(f"{src}: contains '</script', cannot be inlined into an HTML page")
    lines = [
        f"// Generated from {src} by sim/report/embed_text.py at build time; do not edit.",
        "#include <cstddef>",
        f"namespace {ns} {{",
        f"extern const unsigned char {sym}[] = {{",
    ]
    for i in range(0, len(data), 20):
        lines.append(",".join(str(b) for b in data[i:i + 20]) + ",")
    lines += [
        "};",
        f"extern const std::size_t {sym}_size = {len(data)};",
        f'extern const char {sym}_version[] = "{version}";',
        f"}}  // namespace {ns}",
        "",
    ]
    with open(out, "w") as f:
        f.write("\n".join(lines))


if __name__ == "__main__":
    main()
