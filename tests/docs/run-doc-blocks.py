#!/usr/bin/env python3
"""Runs every fenced code block of README.md and docs/**/*.md (issue #14).

ctest `docs.examples` runs this over the tree, `docs.examples-catch-broken`
over tests/docs/broken/ (every block there must fail). The convention, for
contributors, is in docs/ARCHITECTURE.md ("Documentation that runs"); in
short, the info string after the opening fence says what a block is:

  sh                    run with bash -euo pipefail, in the document's scratch
                        directory (a stand-in for the repository root: the
                        source tree's folders, build/{dev,release,asan,bench}
                        holding the built programs, `swarmnet` and the
                        examples on PATH). Blocks of one document share it,
                        in document order.
  sh no-run             not run; every command in it is checked as an
                        exception below is (the doc says why next to it).
  console               `$ COMMAND` lines are run like `sh`; the lines after
                        each are its expected stdout. A line `...` stands for
                        any number of lines; wall-clock times are masked
                        (MASKS). `console exit=N`: the commands exit N.
  toml scenario|sweep|fragment [file=NAME]
                        written to NAME (default doc-<doc>-<line>.toml) and
                        validated: `swarmnet run --check` / `swarmnet sweep
                        --check`; a fragment is part of a scenario file,
                        checked on top of `base = "fig2"`.
  sql [db=FILE] [empty-ok]
                        run with Python's sqlite3 against FILE (default
                        results.db) in the scratch directory, which earlier
                        blocks must have made; an error fails, so does an
                        empty result unless `empty-ok`.
  cpp                   a complete program: compiled (syntax only) against
                        the source tree's headers.
  LANG excerpt          part of a file (cpp, cmake, json, ...): not executed.
  text                  output or notation that no command here produces.

Anything else (also no info string) is an error. Commands that rebuild,
install, or run for minutes are never run: EXCEPTIONS lists each, with why
and what is checked instead (the program exists and accepts every option the
document gives it), and the block goes on.
"""
import argparse
import fnmatch
import glob
import os
import re
import shlex
import shutil
import sqlite3
import subprocess
import sys

# --- The exceptions: commands a document shows that ctest must not run. ---
# (command as the document writes it (a glob), glob on its arguments, why,
# what is checked instead). Checks:
#   script    the script exists and is executable; each --option and each
#             -DNAME it is given occurs in the script / the CMake files
#   cmake     cmake exists; each -DNAME is an option the CMake files define
#   launcher  the tool exists; the command it launches is checked (as a
#             swarmnet run/sweep with --check, any other program with --help)
#   help      the program exists and its --help lists every --option used
#   check     swarmnet with --check added: parses every option and
#             validates every file, runs nothing
#   exists    the program exists
EXCEPTIONS = [
    ("scripts/test", "*", "rebuilds the tree twice and runs every test (about 17 min)", "script"),
    ("scripts/demo", "*", "installs packages and rebuilds build/release", "script"),
    ("scripts/install-deps", "*", "installs Debian packages (root, network)", "script"),
    ("scripts/build", "*", "configures and builds a tree (minutes)", "script"),
    ("scripts/validate", "*", "the 240-point saturation grid, replicated (tens of minutes)",
     "script"),
    ("scripts/compare-ns3", "*", "builds swarmnet and ns-3 programs, runs both (tens of minutes)",
     "script"),
    ("scripts/fuzz", "*", "builds with clang and fuzzes for minutes", "script"),
    ("scripts/compare-outputs", "*", "builds another revision", "script"),
    ("scripts/reproduce-figures", "*", "100 full runs of the paper's figures (minutes)", "script"),
    ("scripts/bench-sweep", "*", "times 40-run sweeps with -j and MPI ranks, repeated (minutes)",
     "script"),
    ("scripts/contour-following", "*", "160 full runs of Figs. 2-5, both step methods (minutes)",
     "script"),
    ("scripts/relay-experiment", "*", "200 full runs of the shadowing experiment (minutes)", "script"),
    ("scripts/bench-swarm", "*", "the swarm scaling benchmark (minutes to hours)", "script"),
    ("scripts/bench-event-queue", "*", "Google Benchmark and callgrind runs of the hold model "
     "(tens of minutes)", "script"),
    ("cmake", "*", "configures, builds or installs a tree (minutes)", "cmake"),
    ("mpiexec", "*", "starts MPI ranks; ctest mpi.* runs the MPI sweep", "launcher"),
    ("mpirun", "*", "starts MPI ranks; ctest mpi.* runs the MPI sweep", "launcher"),
    ("valgrind", "*", "callgrind runs the program 50 times slower", "launcher"),
    ("/usr/bin/time", "*", "times a benchmark run", "launcher"),
    ("callgrind_annotate", "*", "reads the valgrind output a check does not make", "exists"),
    ("build/bench/*", "*", "the Release benchmark tree: measurements of seconds to minutes",
     "help"),
    ("swarmnet", "sweep *-20-runs.toml*", "20 full runs of a figure (a minute or more under "
     "the sanitizers)", "check"),
]
# Masks applied to expected and actual output of `console` blocks.
MASKS = [(re.compile(r"wall \d+(\.\d+)? s"), "wall <seconds> s")]
BLOCK_TIMEOUT_S = 600

FENCE = re.compile(r"^( {0,3})(```+|~~~+)\s*(.*)$")


def Blocks(path):
    """(line, info words, body) of every fenced block in a Markdown file."""
    lines = open(path, encoding="utf-8").read().split("\n")
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        start, fence, info = i + 1, m.group(2), m.group(3).strip()
        body = []
        i += 1
        while i < len(lines) and not (lines[i].strip().startswith(fence[0] * len(fence))
                                      and lines[i].strip().strip(fence[0]) == ""):
            body.append(lines[i])
            i += 1
        if i >= len(lines):
            raise SystemExit(f"{path}:{start}: code block never closed")
        i += 1
        # A fixture states why its block must fail: `<!-- expect: TEXT -->`
        # on the nearest non-blank line above the fence.
        k = start - 2
        while k >= 0 and not lines[k].strip():
            k -= 1
        m = re.match(r"^<!-- expect: (.*) -->$", lines[k].strip()) if k >= 0 else None
        yield start, info.split(), "\n".join(body) + "\n", (m.group(1) if m else None)


class Scratch:
    """A stand-in for the repository root, made fresh for each document."""

    def __init__(self, root, args):
        self.root = root
        self.args = args
        if os.path.exists(root):
            shutil.rmtree(root)
        os.makedirs(root)
        src = args.source
        for entry in sorted(os.listdir(src)):
            if entry in ("build", "scripts", ".git") or entry.startswith("."):
                continue
            os.symlink(os.path.join(src, entry), os.path.join(root, entry))
        self.bin = os.path.join(root, ".doc-bin")
        os.makedirs(self.bin)
        os.makedirs(os.path.join(root, "home"))
        self.log = os.path.join(root, ".doc-checks.log")
        # scripts/: every script, excepted ones as shims.
        os.makedirs(os.path.join(root, "scripts"))
        for f in sorted(os.listdir(os.path.join(src, "scripts"))):
            self.Place(f"scripts/{f}", os.path.join(src, "scripts", f))
        # build/<tree>/...: the programs of the build under test.
        programs = []
        for sub in ("apps/swarmnet", "examples", "bench"):
            d = os.path.join(args.build, sub)
            if os.path.isdir(d):
                for f in sorted(os.listdir(d)):
                    p = os.path.join(d, f)
                    if os.path.isfile(p) and os.access(p, os.X_OK):
                        programs.append((f"{sub}/{f}", p))
        # Programs the sources define that this build leaves out get a shim
        # too, which says so (see NotBuilt).
        built = {rel for rel, _ in programs}
        for sub in ("bench", "examples"):
            for f in sorted(glob.glob(os.path.join(src, sub, "*.cc"))):
                rel = f"{sub}/{os.path.splitext(os.path.basename(f))[0]}"
                if rel not in built:
                    programs.append((rel, os.path.join(args.build, rel)))
        for tree in ("dev", "release", "asan", "bench"):
            for rel, real in programs:
                self.Place(f"build/{tree}/{rel}", real)
        # PATH: swarmnet, the examples, and the excepted tools.
        for rel, real in programs:
            if rel.startswith(("apps/", "examples/")):
                self.Place(f".doc-bin/{os.path.basename(rel)}", real,
                           name=os.path.basename(rel))
        for cmd, _, _, _ in EXCEPTIONS:
            if "/" not in cmd and "*" not in cmd and cmd != "swarmnet":
                self.Shim(f".doc-bin/{cmd}", cmd)

    def Place(self, rel, real, name=None):
        dest = os.path.join(self.root, rel)
        os.makedirs(os.path.dirname(dest), exist_ok=True)
        written = name or rel
        if os.path.basename(real) == "swarmnet":
            self.Shim(rel, "swarmnet")  # checks its exceptions, else runs it
        elif Excepted(written, None) or not os.path.exists(real):
            self.Shim(rel, written)
        else:
            os.symlink(real, dest)

    def Shim(self, rel, written):
        dest = os.path.join(self.root, rel)
        with open(dest, "w") as f:
            f.write("#!/bin/sh\nexec " + shlex.quote(sys.executable) + " " +
                    shlex.quote(os.path.abspath(__file__)) + " --shim " + shlex.quote(written) +
                    " " + self.args.shim_args + ' -- "$@"\n')
        os.chmod(dest, 0o755)

    def Env(self):
        env = dict(os.environ)
        env["PATH"] = self.bin + os.pathsep + env["PATH"]
        env["HOME"] = os.path.join(self.root, "home")
        env["DOC_SCRATCH"] = self.root
        return env


def Excepted(written, argv):
    """The EXCEPTIONS entry for a command, or None."""
    for cmd, arg_glob, reason, check in EXCEPTIONS:
        if not fnmatch.fnmatchcase(written, cmd):
            continue
        if argv is None:
            if arg_glob == "*":
                return (cmd, reason, check)
            continue
        if fnmatch.fnmatchcase(" ".join(argv), arg_glob):
            return (cmd, reason, check)
    return None


class CheckFailed(Exception):
    pass


class NotBuilt(Exception):
    """A program of a part this build leaves out (the ASan build has no bench/)."""


class Checker:
    """Checks a command without running it (see EXCEPTIONS)."""

    def __init__(self, args, scratch_root, cwd):
        self.args = args
        self.root = scratch_root
        self.cwd = cwd

    def Resolve(self, word):
        """(kind, real path) of a command word: kind is swarmnet, ours or system."""
        if "/" not in word:
            if word == "swarmnet":
                return "swarmnet", self.args.swarmnet
            for sub in ("examples", "bench"):
                p = os.path.join(self.args.build, sub, word)
                if os.path.isfile(p):
                    return "ours", p
            # The real tool, not a shim of this script.
            path = os.pathsep.join(d for d in os.environ.get("PATH", "").split(os.pathsep)
                                   if not d.endswith(".doc-bin"))
            p = shutil.which(word, path=path)
            if p is None:
                raise CheckFailed(f"{word}: not found on PATH")
            return "system", p
        path = word if os.path.isabs(word) else os.path.normpath(os.path.join(self.cwd, word))
        rel = os.path.relpath(path, self.root) if self.root else None
        if rel and not rel.startswith(".."):
            m = re.match(r"build/[^/]+/(.*)$", rel)
            if m:
                real = os.path.join(self.args.build, m.group(1))
                if not os.path.isdir(os.path.join(self.args.build, m.group(1).split("/")[0])):
                    raise NotBuilt(f"{word}: {m.group(1).split('/')[0]}/ is not built in "
                                   f"{self.args.build}; checked in a build that has it")
                if not os.path.isfile(real):
                    raise CheckFailed(f"{word}: no such program in the build")
                return ("swarmnet" if os.path.basename(real) == "swarmnet" else "ours"), real
            if rel.startswith("scripts/"):
                real = os.path.join(self.args.source, rel)
                if not os.access(real, os.X_OK):
                    raise CheckFailed(f"{word}: no such executable script")
                return "script", real
        if not os.access(path, os.X_OK):
            raise CheckFailed(f"{word}: no such program")
        return "system", path

    @staticmethod
    def Options(argv):
        return [a.split("=", 1)[0] for a in argv if a.startswith("--") and len(a) > 2]

    def CMakeNames(self, argv):
        names = []
        for i, a in enumerate(argv):
            if a == "-D" and i + 1 < len(argv):
                a = "-D" + argv[i + 1]
            if a.startswith("-D") and len(a) > 2:
                names.append(re.split(r"[:=]", a[2:], maxsplit=1)[0])
        text = ""
        for f in [os.path.join(self.args.source, "CMakeLists.txt")] + glob.glob(
                os.path.join(self.args.source, "cmake", "*")):
            text += open(f, encoding="utf-8", errors="replace").read()
        for n in names:
            if not n.startswith("CMAKE_") and n not in text:
                raise CheckFailed(f"-D{n}: no such option in CMakeLists.txt or cmake/")
        return names

    def Help(self, real, argv, written):
        try:
            out = subprocess.run([real, "--help"], capture_output=True, text=True, timeout=60)
        except OSError as e:
            raise CheckFailed(f"{written} --help: {e}")
        text = out.stdout + out.stderr
        if out.returncode != 0:
            raise CheckFailed(f"{written} --help: exit {out.returncode}: {text[-400:]}")
        for o in self.Options(argv):
            if not re.search(re.escape(o) + r"(?![\w-])", text):
                raise CheckFailed(f"{written}: option {o} is not in its --help")
        return f"--help lists {' '.join(self.Options(argv)) or '(no options used)'}"

    def Swarmnet(self, argv, written):
        if argv and argv[0] in ("run", "sweep"):
            out = subprocess.run([self.args.swarmnet] + argv + ["--check"], capture_output=True,
                                 text=True, cwd=self.cwd, timeout=300)
            if out.returncode != 0:
                raise CheckFailed(f"{written} {shlex.join(argv)} --check: exit "
                                  f"{out.returncode}: {(out.stdout + out.stderr).strip()}")
            return "--check: " + out.stdout.strip()
        if argv and not argv[0].startswith("-"):
            return self.SubHelp(argv[0], argv[1:], written)
        return self.Help(self.args.swarmnet, argv, written)

    def SubHelp(self, sub, argv, written):
        out = subprocess.run([self.args.swarmnet, sub, "--help"], capture_output=True, text=True,
                             timeout=60)
        if out.returncode != 0:
            raise CheckFailed(f"{written} {sub} --help: exit {out.returncode}")
        for o in self.Options(argv):
            if not re.search(re.escape(o) + r"(?![\w-])", out.stdout):
                raise CheckFailed(f"{written} {sub}: option {o} is not in its --help")
        return f"swarmnet {sub} --help lists {' '.join(self.Options(argv)) or '(no options)'}"

    def Check(self, written, argv, rule=None):
        """Checks one command (its words after expansion); returns what was checked."""
        try:
            kind, real = self.Resolve(written)
        except NotBuilt as e:
            return f"not checked here: {e}"
        if rule is None:
            rule = {"swarmnet": "check", "ours": "help", "script": "script"}.get(kind, "exists")
        if rule == "exists":
            return f"{real} exists"
        if rule == "check":
            return self.Swarmnet(argv, written)
        if rule == "help":
            if kind == "swarmnet":
                return self.Swarmnet(argv, written)
            return self.Help(real, argv, written)
        if rule == "script":
            text = open(real, encoding="utf-8", errors="replace").read()
            for o in self.Options(argv):
                if o not in text:
                    raise CheckFailed(f"{written}: option {o} does not occur in the script")
            self.CMakeNames(argv)
            return f"{written} exists" + (
                f", takes {' '.join(self.Options(argv))}" if self.Options(argv) else "")
        if rule == "cmake":
            names = self.CMakeNames(argv)
            return f"{real} exists" + (f"; -D{', -D'.join(names)} defined" if names else "")
        if rule == "launcher":
            for i, a in enumerate(argv):
                try:
                    k, _ = self.Resolve(a)
                except NotBuilt as e:
                    return f"{real} exists; not checked here: {e}"
                except CheckFailed:
                    continue
                if k in ("swarmnet", "ours"):
                    inner = Excepted(a if "/" not in a else os.path.relpath(
                        os.path.normpath(os.path.join(self.cwd, a)), self.root), argv[i + 1:])
                    what = self.Check(a, argv[i + 1:], inner[2] if inner else "help")
                    return f"{real} exists; {a}: {what}"
            raise CheckFailed(f"{written}: cannot find the program it launches in "
                              f"{shlex.join(argv)}")
        raise CheckFailed(f"unknown check {rule}")


def ShimMain(args):
    """A shim: an excepted command is checked, anything else runs for real."""
    written, argv = args.shim, args.rest
    root = os.environ.get("DOC_SCRATCH", "")
    entry = Excepted(written, argv)
    if entry is None and written == "swarmnet":
        os.execv(args.swarmnet, [args.swarmnet] + argv)
    # A shim's name is relative to the scratch root, its arguments to the cwd.
    word = os.path.join(root, written) if "/" in written and not os.path.isabs(written) else written
    checker = Checker(args, root, os.getcwd())
    try:
        if entry is None:  # a program this build lacks (Scratch places a shim for it)
            kind, real = checker.Resolve(word)
            os.execv(real, [real] + argv)
        what = checker.Check(word, argv, entry[2])
    except (CheckFailed, NotBuilt) as e:
        print(f"doc-check: {written} {shlex.join(argv)}: {e}", file=sys.stderr)
        return 1
    with open(os.path.join(root, ".doc-checks.log"), "a") as log:
        log.write(f"not run: {written} {shlex.join(argv)} ({entry[1]}); checked: {what}\n")
    return 0


def SplitCommands(body):
    """The simple commands of a shell block (for `sh no-run`), as word lists:
    lines joined at a trailing backslash, comments dropped, split at | & ; ( ),
    redirections and their targets dropped, leading VAR=value assignments
    remembered and $VAR / ${VAR} expanded from them."""
    variables = {}
    result = []
    for line in re.sub(r"\\\n", " ", body).split("\n"):
        lex = shlex.shlex(line, posix=True, punctuation_chars="|&;<>()")
        lex.whitespace_split = True
        lex.commenters = "#"
        commands, words, redirect = [], [], False
        for tok in list(lex) + [";"]:
            if set(tok) <= set("|&;()"):
                commands.append(words)
                words = []
            elif set(tok) <= set("<>"):
                redirect = True
            elif redirect:
                redirect = False
            else:
                words.append(tok)
        for words in commands:
            while words and re.match(r"^[A-Za-z_][A-Za-z0-9_]*=", words[0]):
                k, v = words.pop(0).split("=", 1)
                variables[k] = v
            words = [re.sub(r"\$\{?([A-Za-z_][A-Za-z0-9_]*)\}?",
                            lambda m: variables.get(m.group(1), m.group(0)), w) for w in words]
            if words:
                result.append(words)
    return result


class Runner:
    def __init__(self, args):
        self.args = args
        self.failures = []
        self.passed = 0
        self.expect = None

    def Fail(self, where, msg):
        if self.args.expect_every_block_fails:
            if self.expect is None or self.expect not in msg:
                self.passed += 1  # failed, but not for the reason the fixture states
                print(f"WRONG {where}: failed without {self.expect!r}: {msg}", flush=True)
                return
            print(f"caught {where}: {msg}", flush=True)
        else:
            print(f"FAIL {where}: {msg}", flush=True)
        self.failures.append(f"{where}: {msg}")

    def Ok(self, where, what):
        self.passed += 1
        print(f"ok   {where}: {what}", flush=True)

    def Shell(self, scratch, script, timeout=BLOCK_TIMEOUT_S):
        # Absolute excepted commands (no PATH lookup) go through their shim.
        for cmd, _, _, _ in EXCEPTIONS:
            if cmd.startswith("/"):
                shim = os.path.join(scratch.bin, "abs" + cmd.replace("/", "_"))
                if not os.path.exists(shim):
                    scratch.Shim(os.path.relpath(shim, scratch.root), cmd)
                script = re.sub(r"(^|[;&|(]\s*)" + re.escape(cmd) + r"(?=\s)",
                                lambda m: m.group(1) + shlex.quote(shim), script, flags=re.M)
        path = os.path.join(scratch.root, ".doc-block.sh")
        with open(path, "w") as f:
            f.write(script)
        open(scratch.log, "w").close()
        try:
            out = subprocess.run(["bash", "-euo", "pipefail", path], cwd=scratch.root,
                                 env=scratch.Env(), capture_output=True, text=True,
                                 timeout=timeout, stdin=subprocess.DEVNULL)
        except subprocess.TimeoutExpired:
            return None, "", f"timed out after {timeout} s", []
        checks = open(scratch.log).read().splitlines()
        return out.returncode, out.stdout, out.stderr, checks

    def Sh(self, where, scratch, body):
        rc, out, err, checks = self.Shell(scratch, body)
        if rc != 0:
            self.Fail(where, f"exit {rc}\n{Tail(out)}{Tail(err)}")
            return
        self.Ok(where, "ran" + "".join(f"\n       {c}" for c in checks))

    def NoRun(self, where, scratch, body):
        checker = Checker(self.args, scratch.root, scratch.root)
        lines = []
        for words in SplitCommands(body):
            written = words[0]
            try:
                entry = Excepted(written, words[1:])
                lines.append(f"{shlex.join(words)}: " +
                             checker.Check(written, words[1:], entry[2] if entry else None))
            except CheckFailed as e:
                self.Fail(where, f"{shlex.join(words)}: {e}")
                return
        self.Ok(where, "not run (sh no-run); checked:" + "".join(f"\n       {c}" for c in lines))

    def Console(self, where, scratch, body, words):
        want_rc = 0
        for w in words:
            if w.startswith("exit="):
                want_rc = int(w[5:])
        items = []  # (command, expected lines)
        lines = body.rstrip("\n").split("\n")
        i = 0
        while i < len(lines):
            line = lines[i]
            if not line.startswith("$ "):
                self.Fail(where, f"console block: output line before any `$ ` command: {line!r}")
                return
            cmd = line[2:]
            while cmd.endswith("\\") and i + 1 < len(lines):
                i += 1
                cmd = cmd[:-1] + "\n" + lines[i]
            i += 1
            expected = []
            while i < len(lines) and not lines[i].startswith("$ "):
                expected.append(lines[i])
                i += 1
            items.append((cmd, expected))
        for cmd, expected in items:
            rc, out, err, _ = self.Shell(scratch, cmd + "\n")
            if rc != want_rc:
                self.Fail(where, f"`{cmd}`: exit {rc}, expected {want_rc}\n{Tail(out)}{Tail(err)}")
                return
            diff = Mismatch(expected, out.split("\n")[:-1] if out.endswith("\n") else
                            out.split("\n"))
            if diff:
                self.Fail(where, f"`{cmd}`: output differs from the document: {diff}")
                return
        self.Ok(where, f"{len(items)} command(s), output as documented")

    def Toml(self, where, scratch, body, words, doc):
        kinds = [w for w in words[1:] if w in ("scenario", "sweep", "fragment")]
        if len(kinds) != 1:
            self.Fail(where, "a toml block says what it is: `toml scenario`, `toml sweep`, "
                      "`toml fragment` (or `toml excerpt`)")
            return
        name = next((w[5:] for w in words if w.startswith("file=")), None)
        if name is None:
            name = f"doc-{os.path.splitext(os.path.basename(doc))[0]}-{where.rsplit(':', 1)[1]}.toml"
        text = body
        if kinds[0] == "fragment" and not re.search(r"^\s*base\s*=", body, re.M):
            text = 'base = "fig2"\n' + body
        path = os.path.join(scratch.root, name)
        with open(path, "w") as f:
            f.write(text)
        sub = "sweep" if kinds[0] == "sweep" else "run"
        out = subprocess.run([self.args.swarmnet, sub, name, "--check"], cwd=scratch.root,
                             capture_output=True, text=True, timeout=300)
        if out.returncode != 0:
            self.Fail(where, f"swarmnet {sub} {name} --check: exit {out.returncode}: "
                      f"{(out.stdout + out.stderr).strip()}")
            return
        self.Ok(where, out.stdout.strip())

    def Sql(self, where, scratch, body, words):
        db = next((w[3:] for w in words if w.startswith("db=")), "results.db")
        path = os.path.join(scratch.root, db)
        if not os.path.isfile(path):
            self.Fail(where, f"no database {db}: an earlier block of the document must make it")
            return
        try:
            con = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
            rows = con.execute(body).fetchall()
            con.close()
        except sqlite3.Error as e:
            self.Fail(where, f"SQL error: {e}")
            return
        if not rows and "empty-ok" not in words:
            self.Fail(where, f"the query returns no rows from {db} (say `sql empty-ok` if "
                      "that is what the document means)")
            return
        self.Ok(where, f"{len(rows)} row(s) from {db}")

    def Cpp(self, where, scratch, body):
        src = os.path.join(scratch.root, ".doc-block.cc")
        with open(src, "w") as f:
            f.write(body)
        cmd = [self.args.cxx, "-std=c++20", "-fsyntax-only", "-Wall", "-Werror"]
        cmd += ["-I" + d for arg in self.args.include for d in arg.split(";") if d]
        cmd.append(src)
        out = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
        if out.returncode != 0:
            self.Fail(where, f"does not compile (say `cpp excerpt` if it is part of a file):\n"
                      f"{Tail(out.stderr)}")
            return
        self.Ok(where, "compiles")

    def Document(self, doc, scratch_dir):
        rel = os.path.relpath(doc, self.args.root)
        scratch = Scratch(os.path.join(scratch_dir, re.sub(r"[^A-Za-z0-9.-]", "_", rel)),
                          self.args)
        for line, words, body, expect in Blocks(doc):
            where = f"{rel}:{line}"
            self.expect = expect
            lang = words[0] if words else ""
            if "excerpt" in words[1:] or lang == "text":
                continue
            if lang == "sh" and "no-run" in words[1:]:
                self.NoRun(where, scratch, body)
            elif lang == "sh" and len(words) == 1:
                self.Sh(where, scratch, body)
            elif lang == "console":
                self.Console(where, scratch, body, words)
            elif lang == "toml":
                self.Toml(where, scratch, body, words, doc)
            elif lang == "sql":
                self.Sql(where, scratch, body, words)
            elif lang == "cpp" and len(words) == 1:
                self.Cpp(where, scratch, body)
            else:
                self.Fail(where, f"info string {' '.join(words)!r}: say what the block is "
                          "(sh, sh no-run, console, toml scenario|sweep|fragment, sql, cpp, "
                          "LANG excerpt, text; tests/docs/run-doc-blocks.py)")


def Mismatch(expected, actual):
    """'' if `actual` matches `expected` (with `...` lines and MASKS), else why."""
    def Norm(line):
        line = line.rstrip()
        for pattern, repl in MASKS:
            line = pattern.sub(repl, line)
        return line
    exp = [Norm(x) for x in expected]
    act = [Norm(x) for x in actual]
    # Each `...` matches any run of lines (fewest first), by backtracking.
    memo = {}

    def Match(i, j):
        key = (i, j)
        if key in memo:
            return memo[key]
        if i == len(exp):
            r = j == len(act)
        elif exp[i] == "...":
            r = any(Match(i + 1, k) for k in range(j, len(act) + 1))
        else:
            r = j < len(act) and exp[i] == act[j] and Match(i + 1, j + 1)
        memo[key] = r
        return r

    if Match(0, 0):
        return ""
    # Report the first expected line that is not found where it should be.
    j = 0
    for line in exp:
        if line == "...":
            continue
        while j < len(act) and act[j] != line:
            j += 1
        if j == len(act):
            return f"the document's line {line!r} is not in the output:\n" + "\n".join(
                "         | " + a for a in act[:60])
        j += 1
    return "extra or missing lines:\n" + "\n".join("         | " + a for a in act[:60])


def Tail(text, n=30):
    lines = text.rstrip().split("\n")
    return "".join("       | " + x + "\n" for x in lines[-n:] if text.strip())


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--source", required=True, help="source tree")
    p.add_argument("--build", required=True, help="build tree under test")
    p.add_argument("--swarmnet", help="the swarmnet program (default BUILD/apps/swarmnet/swarmnet)")
    p.add_argument("--root", help="where the documents are (default SOURCE)")
    p.add_argument("--scratch", help="scratch directory (made fresh per document)")
    p.add_argument("--cxx", default="c++")
    p.add_argument("--include", action="append", default=[], help="include directory for cpp")
    p.add_argument("--expect-every-block-fails", action="store_true",
                   help="for the broken fixture: pass only if every block fails")
    p.add_argument("--shim")
    p.add_argument("docs", nargs="*", help="documents (default README.md and docs/**/*.md)")
    argv = sys.argv[1:]
    rest = []
    if "--" in argv:
        k = argv.index("--")
        argv, rest = argv[:k], argv[k + 1:]
    args = p.parse_args(argv)
    args.rest = rest
    args.source = os.path.abspath(args.source)
    args.build = os.path.abspath(args.build)
    args.root = os.path.abspath(args.root or args.source)
    args.swarmnet = os.path.abspath(args.swarmnet or
                                    os.path.join(args.build, "apps/swarmnet/swarmnet"))
    args.shim_args = " ".join(shlex.quote(a) for a in
                              ["--source", args.source, "--build", args.build,
                               "--swarmnet", args.swarmnet])
    if args.shim:
        return ShimMain(args)
    docs = [os.path.abspath(d) for d in args.docs] or (
        [os.path.join(args.root, "README.md")] if os.path.isfile(
            os.path.join(args.root, "README.md")) else []) + sorted(
        glob.glob(os.path.join(args.root, "docs", "**", "*.md"), recursive=True))
    if not docs:
        print("no documents found", file=sys.stderr)
        return 1
    scratch = os.path.abspath(args.scratch or "doc-blocks-scratch")
    runner = Runner(args)
    for doc in docs:
        runner.Document(doc, scratch)
    total = runner.passed + len(runner.failures)
    if args.expect_every_block_fails:
        if runner.passed or not runner.failures:
            print(f"{runner.passed} of {total} deliberately broken blocks passed or failed for "
                  "another reason than their `<!-- expect: ... -->`", file=sys.stderr)
            return 1
        print(f"all {total} deliberately broken blocks were caught")
        return 0
    print(f"{runner.passed} block(s) ok, {len(runner.failures)} failed, in {len(docs)} document(s)")
    return 1 if runner.failures else 0


if __name__ == "__main__":
    sys.exit(main())
