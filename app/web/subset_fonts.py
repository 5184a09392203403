#!/usr/bin/python3
"""subset_fonts: the fonts the browser build embeds, cut from the system's Debian fonts.

Reads the font paths (under /usr/share/fonts) from app/render/imgui_layer.hpp and the app's glyph
ranges (kGlyphRanges) from imgui_layer.cpp, so both stay in one place; writes each font, cut with
fontTools (Debian python3-fonttools), to OUT/<its path below /usr/share/fonts>, for the build to
embed at its system path (--embed-file OUT@/usr/share/fonts). The Latin/Greek/symbol fonts (DejaVu)
keep kGlyphRanges; the CJK font keeps every character of the catalogue (app/text/*.def) at or above
U+2000 plus GB2312 level 1 (3,755 common hanzi, for node names typed in Chinese) and CJK punctuation.
It does NOT change what the app asks for at run time: a glyph left out draws as ImGui's missing glyph.

usage: subset_fonts.py SOURCE_DIR OUT_DIR STAMP
"""
import pathlib
import re
import sys

from fontTools import subset

FONTS_ROOT = "/usr/share/fonts/"


def glyph_ranges(layer_cpp: str) -> list[tuple[int, int]]:
    m = re.search(r"kGlyphRanges\[\]\s*=\s*\{(.*?)\};", layer_cpp, re.S)
    if not m:
        sys.exit("subset_fonts: kGlyphRanges not found in imgui_layer.cpp")
    body = re.sub(r"/\*.*?\*/", "", m.group(1), flags=re.S)
    values = [int(v, 16) for v in re.findall(r"0x[0-9A-Fa-f]+", body)]
    return list(zip(values[0::2], values[1::2]))


def gb2312_level1() -> set[int]:
    chars = set()
    for row in range(0xB0, 0xD8):
        for cell in range(0xA1, 0xFF):
            try:
                chars.add(ord(bytes([row, cell]).decode("gb2312")))
            except UnicodeDecodeError:
                pass
    return chars


def cut(source: str, out: pathlib.Path, unicodes: set[int]) -> None:
    options = subset.Options()
    options.font_number = 0  # a .ttc's first face, as the app's cjkFontNo
    options.layout_features = ["*"]
    options.name_IDs = ["*"]
    options.notdef_outline = True
    options.hinting = False
    options.drop_tables += ["FFTM"]  # FontForge's timestamps: nothing to keep
    font = subset.load_font(source, options)
    subsetter = subset.Subsetter(options)
    subsetter.populate(unicodes=sorted(unicodes))
    subsetter.subset(font)
    out.parent.mkdir(parents=True, exist_ok=True)
    subset.save_font(font, str(out), options)


def main() -> None:
    source_dir, out_dir, stamp = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
    header = (source_dir / "app/render/imgui_layer.hpp").read_text(encoding="utf-8")
    layer_cpp = (source_dir / "app/render/imgui_layer.cpp").read_text(encoding="utf-8")
    paths = sorted(set(re.findall(r'"(' + re.escape(FONTS_ROOT) + r'[^"]+)"', header)))
    latin = set()
    for lo, hi in glyph_ranges(layer_cpp):
        latin.update(range(lo, hi + 1))
    catalogue = set()
    for def_file in sorted((source_dir / "app/text").glob("*.def")):
        catalogue.update(ord(c) for c in def_file.read_text(encoding="utf-8") if ord(c) >= 0x2000)
    cjk = (catalogue | gb2312_level1() | set(range(0x3000, 0x3040)) | set(range(0xFF00, 0xFF70))) - latin
    cjk |= set(range(0x20, 0x7F))  # the font's own ASCII, for a face that is drawn alone
    for path in paths:
        if "wqy" in path or "cjk" in path.lower():
            unicodes = cjk
        else:
            unicodes = latin
        out = out_dir / path[len(FONTS_ROOT):]
        cut(path, out, unicodes)
        print(f"subset_fonts: {out.relative_to(out_dir)}: {out.stat().st_size // 1024} KiB ({len(unicodes)} codepoints asked)")
    stamp.write_text("\n".join(paths) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
