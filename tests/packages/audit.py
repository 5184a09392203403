#!/usr/bin/python3
"""The package audit: every system file that skewlab or its tests open or run must come from a
package of scripts/common.sh's list (SKEWLAB_PACKAGES) or from one of their dependencies.

What it does: reads the files that were really opened and run, from two sources,
  * an strace log of the test suite (scripts/test.sh runs the release suite under
    `strace --seccomp-bpf -f -e trace=open,openat,execve -e status=successful`), and
  * `ldd` of every ELF file of the build tree (libraries linked but not loaded by a test),
and looks each one up in dpkg's file lists (what `dpkg -S` reads). A file fails when its package
is neither in the list, nor a dependency (Depends, Pre-Depends, through virtual packages and
alternatives, recursively) of one, nor part of every Debian root (Essential or Priority required:
what `mmdebstrap --variant=minbase` installs). A file that no package owns fails too (installed by
hand: /usr/local, pyenv, a copied font), unless it is one that dpkg's maintainer scripts generate
(caches, compiled Python, /etc written at install). Files read only where present (OPTIONAL below)
are not held to the list.
What it does NOT do: run anything itself, or look at files under the source or build tree, /tmp,
/proc, /sys, /dev, /run and $HOME's caches.

Usage: audit.py --packages-from scripts/common.sh --trace TRACE --build-dir DIR [--source-dir DIR]
                [--without PKG]  (audit the list without PKG: how a missing entry is caught)
Exit 0 when every file passes; 1 with one line per file that does not; 2 on bad input; 77 (skip)
without a trace.
"""
import argparse
import fnmatch
import os
import re
import subprocess
import sys

# Files that no package owns because a maintainer script, a trigger or the system writes them.
GENERATED = [
    "/etc/*", "/usr/lib/locale/locale-archive", "*/__pycache__/*.pyc", "*.cache",
    "/usr/share/mime/*", "/usr/lib/*/gdk-pixbuf-2.0/*/loaders.cache",
    "/var/lib/*", "/var/cache/*", "/usr/share/fonts/*.uuid", "*/.uuid",
]
# Files that the C library, Python and GLib read only where they exist, and do without elsewhere:
# a fresh root has none of them and nothing changes. (A .pth in a site folder is read by every
# python3 start; locale.alias and translations only when another package installed them.)
OPTIONAL = [
    "/usr/lib/python3/dist-packages/*.pth", "/usr/local/lib/python3*/dist-packages/*.pth",
    "/usr/share/locale/locale.alias", "/usr/share/locale/*/LC_MESSAGES/*.mo",
    "/usr/share/glib-2.0/schemas/gschemas.compiled",
]
IGNORED_PREFIXES = ["/proc/", "/sys/", "/dev/", "/run/", "/tmp/", "/var/tmp/"]


def fail_usage(message):
    print(f"audit.py: {message}", file=sys.stderr)
    sys.exit(2)


def listed_packages(common_sh, without):
    out = subprocess.run(["bash", "-c", 'source "$1" >/dev/null; printf "%s\\n" "${SKEWLAB_PACKAGES[@]}"',
                          "audit", common_sh], capture_output=True, text=True)
    if out.returncode != 0 or not out.stdout.strip():
        fail_usage(f"could not read SKEWLAB_PACKAGES from {common_sh}: {out.stderr.strip()}")
    names = [n for n in out.stdout.split() if n]
    return [n for n in names if n not in without]


def installed_packages():
    """name -> (essential_or_required, [dependency groups: [alternatives]]), provides -> names."""
    fmt = "${Package}\t${Status}\t${Essential}\t${Priority}\t${Provides}\t${Depends}\t${Pre-Depends}\n"
    out = subprocess.run(["dpkg-query", "-W", "-f", fmt], capture_output=True, text=True, check=True).stdout
    packages, providers = {}, {}
    for line in out.splitlines():
        name, status, essential, priority, provides, depends, predepends = (line.split("\t") + [""] * 7)[:7]
        if not status.endswith(" installed"):
            continue
        groups = []
        for field in (depends, predepends):
            for group in filter(None, (g.strip() for g in field.split(","))):
                groups.append([re.sub(r"[ (:].*", "", alt.strip()) for alt in group.split("|")])
        packages[name] = (essential == "yes" or priority == "required", groups)
        for p in filter(None, (re.sub(r"[ (:].*", "", x.strip()) for x in provides.split(","))):
            providers.setdefault(p, []).append(name)
    return packages, providers


def closure(roots, packages, providers):
    """Every installed package a root needs, with the root that brought it in."""
    via = {}
    stack = [(r, r) for r in roots if r in packages]
    while stack:
        name, root = stack.pop()
        if name in via:
            continue
        via[name] = root
        for group in packages[name][1]:
            for alt in group:
                for real in ([alt] if alt in packages else []) + providers.get(alt, []):
                    if real in packages and real not in via:
                        stack.append((real, root))
    return via


def file_owners():
    """path -> package, from dpkg's file lists (the database `dpkg -S` searches)."""
    owners = {}
    info = "/var/lib/dpkg/info"
    for entry in os.listdir(info):
        if not entry.endswith(".list"):
            continue
        package = entry[:-5].split(":")[0]
        with open(os.path.join(info, entry), encoding="utf-8", errors="surrogateescape") as f:
            for path in f:
                owners.setdefault(path.rstrip("\n"), package)
    return owners


def owner_of(path, owners):
    """The package that owns path, trying it as written, resolved, and across the /usr merge."""
    candidates = [path, os.path.realpath(path)]
    for p in list(candidates):
        for top in ("/lib", "/lib64", "/bin", "/sbin"):
            if p.startswith(top + "/"):
                candidates.append("/usr" + p)
            if p.startswith("/usr" + top + "/"):
                candidates.append(p[4:])
    for c in candidates:
        if c in owners:
            return owners[c]
    return None


TRACE_LINE = re.compile(r'^(\d+)\s+(?:\d+:\d+:\d+(?:\.\d+)?\s+)?(execve|execveat|openat2?|open)\((.*)')
QUOTED = re.compile(r'"((?:[^"\\]|\\.)*)"')


def traced_files(trace):
    """path -> the program whose process opened or ran it first."""
    files, program = {}, {}
    with open(trace, encoding="utf-8", errors="surrogateescape") as f:
        for line in f:
            m = TRACE_LINE.match(line)
            if not m:
                continue
            pid, call, args = m.groups()
            strings = QUOTED.findall(args)
            if not strings:
                continue
            path = strings[0]
            if call.startswith("execve"):
                program[pid] = path
            elif not path.startswith("/"):
                continue  # relative to the test's working folder: the build tree
            files.setdefault(path, program.get(pid, f"process {pid}"))
    return files


def linked_files(build_dir):
    """Libraries that the build's ELF files link, from ldd: path -> the ELF file."""
    files = {}
    for top, _, names in os.walk(build_dir):
        for name in names:
            path = os.path.join(top, name)
            try:
                with open(path, "rb") as f:
                    header = f.read(18)
            except OSError:
                continue
            # ELF executables and shared objects (e_type 2, 3); object files (1) link nothing.
            if len(header) < 18 or header[:4] != b"\x7fELF" or header[16] not in (2, 3):
                continue
            out = subprocess.run(["ldd", path], capture_output=True, text=True)
            for m in re.finditer(r"(?:=>\s*)?(/\S+)\s+\(0x", out.stdout):
                files.setdefault(m.group(1), os.path.relpath(path, build_dir))
    return files


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--packages-from", required=True)
    ap.add_argument("--trace", required=True)
    ap.add_argument("--build-dir", required=True)
    ap.add_argument("--source-dir", default=None)
    ap.add_argument("--without", action="append", default=[])
    args = ap.parse_args()
    if not os.path.isfile(args.trace) or os.path.getsize(args.trace) == 0:
        print(f"SKIPPED: no trace at {args.trace}: scripts/test.sh writes it while it runs the whole "
              "release suite under strace")
        return 77

    roots = listed_packages(args.packages_from, set(args.without))
    packages, providers = installed_packages()
    missing = [r for r in roots if r not in packages]
    base = [n for n, (required, _) in packages.items() if required]
    allowed = closure(roots + base, packages, providers)
    owners = file_owners()

    inside = [os.path.realpath(d) + "/" for d in (args.build_dir, args.source_dir) if d]
    home = os.environ.get("HOME", "/root").rstrip("/") + "/"
    users = dict(linked_files(args.build_dir))
    for path, who in traced_files(args.trace).items():
        users.setdefault(path, who)

    problems, checked = [], 0
    for path in sorted(users):
        real = os.path.realpath(path)
        if any(real.startswith(p) or path.startswith(p) for p in inside + IGNORED_PREFIXES):
            continue
        if not os.path.isfile(real):
            continue  # folders belong to many packages; a file gone since is a test's temp file
        if any(fnmatch.fnmatch(path, g) for g in OPTIONAL):
            continue
        in_home = path.startswith(home) or real.startswith(home)
        if in_home and not (os.access(real, os.X_OK) or ".so" in os.path.basename(real)):
            continue  # a cache or profile a test's program wrote under $HOME
        checked += 1
        package = owner_of(path, owners)
        who = users[path]
        if package is None:
            if not in_home and any(fnmatch.fnmatch(path, g) or fnmatch.fnmatch(real, g) for g in GENERATED):
                continue
            problems.append(f"{path} belongs to no package (installed by hand?); used by {who}")
        elif package not in allowed:
            problems.append(f"{path} belongs to {package}, which is not in {args.packages_from}'s "
                            f"SKEWLAB_PACKAGES nor a dependency of one; used by {who}")
    for name in missing:
        problems.append(f"{name} is in SKEWLAB_PACKAGES but not installed")
    for line in problems:
        print(f"package audit: {line}")
    print(f"package audit: {checked} system files checked against {len(roots)} listed packages "
          f"({len(allowed)} with their dependencies and the base system): {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
