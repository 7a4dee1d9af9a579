#!/usr/bin/python3
"""Every command shown in README.md, docs/*.md and models/**/README.md runs as written.

    check_doc_commands.py AUVNAV SOURCE_DIR SCRATCH_DIR [--jobs N] [--max-seconds S] [--list]

The commands are those of the Markdown code blocks: ```sh (bash, shell) blocks, the `$ ` lines of
unlabelled blocks (a command and its output), and 4-space indented blocks that start with a
command (build/release/bin/auvnav, auvnav, ./scripts/, apps/plot/, /usr/bin/python3, cmake,
mpirun, an environment assignment, a `for` loop, ...). Lines ending in a backslash are joined,
comments dropped, `for` loops expanded (their words globbed from the source folder), shell
variables set in a document (`B=build/release/bin/auvnav`) carried to its later blocks. A
synopsis line is read as its shortest form: `[optional groups]` and `...` are left out (their
options still checked), `a|b|c` is each of a, b and c, and `auvnav x ... | y ...` two commands.

Each command is then, from the source folder:

- run, if short (an example mission, a plan, a map, an export, a trial, a plot, `controllers`,
  `version`, a compare, collect or evaluate estimated at a few seconds): every --out goes to a
  folder of SCRATCH_DIR (one is added where the subcommand would write a default folder), names
  that an earlier command of the same document wrote are read from there, and placeholders take a
  value from PLACEHOLDERS below (files and folders the checker makes first: a run, a comparison,
  shards, datasets, a training run's curves, a survey grid). It must exit 0;
- checked only, if long (training, sweeps, 1000-episode compares, MPI and Slurm launches,
  benchmarks, the project's scripts, an installed tree): the subcommand exists, every --option
  appears in `auvnav SUB --help`, every controller is registered (`auvnav controllers`), and
  every file it names exists in the source tree, is written by another documented command, or
  (for a command of the past) exists in git at a commit the surrounding text names;
- skipped, with the reason, if it cannot be either (a placeholder without a value, an install).

Static checks apply to run commands too. Exit status 1 if any command fails; the summary lists
each failure with its document and line.
"""

import argparse
import concurrent.futures
import glob
import itertools
import os
import re
import shlex
import shutil
import subprocess
import sys
import threading
import time

DOCS = ["README.md", "docs/*.md", "models/README.md", "models/*/README.md"]

# Placeholders of the documents and the concrete values they take when a command runs.
# (option before the word or None, the word, replacement words). "@NAME" is a fixture the checker
# makes (FIXTURES); "@NAME:copy" a fresh copy of it for the one command (which may write into it).
PLACEHOLDERS = [
    (None, "SUITE.yaml#K", ["examples/suites/walls100.yaml#3"]),
    (None, "MISSION.yaml", ["examples/missions/fig10_dynamic.yaml"]),
    (None, "SUITE.yaml", ["examples/suites/dynamic100.yaml"]),
    (None, "SWEEP.yaml", ["examples/training/sweep_cql_heads_seeds.yaml"]),
    (None, "CONFIG", ["examples/training/sac.yaml"]),
    (None, "POLICY_DIR", ["models/sac"]),
    ("--controllers", "A,B,C", ["pid_apf,sac,los_pid"]),
    ("--controller", "NAME", ["pid_apf"]),
    ("--planner", "NAME", ["RRTConnect"]),
    ("--planners", "A,B", ["RRTConnect,RRT"]),
    ("--episodes", "N", ["5"]),
    ("--threads", "N", ["2"]),
    ("--parts", "N", ["2"]),
    ("--runs", "N", ["2"]),
    ("--shard", "K/N", ["0/2"]),
    ("--seed", "S", ["1"]),
    ("--seed", "N", ["2"]),
    ("--time", "S", ["1"]),
    (None, "DIR_OR_FILES", ["examples/missions/window_wall.yaml", "examples/missions/pillar_field.yaml"]),
    (None, "SHARD_DIR", ["@shard0", "@shard1"]),
    (None, "DIR/trajectory.csv", ["@run:copy/trajectory.csv"]),
    (None, "COMPARE_DIR", ["@compare:copy"]),
    (None, "RUN_DIR", ["@train_run:copy"]),
    (None, "DIR", ["@run:copy"]),
    ("--dataset", "FILE", ["@data.h5"]),
    (None, "data.h5", ["@data.h5"]),
    (None, "a.h5", ["@a.h5"]),
    (None, "b.h5", ["@b.h5"]),
    (None, "seabed.csv", ["@seabed.csv"]),  # docs/mission-format.md: an 11 x 11 grid, 2 m, 15 m deep
]

# What the checker makes first, when a command needs it: auvnav arguments (OUT: the fixture's path)
# or a Python function of the path.
FIXTURES = {
    "run": ["run", "examples/missions/fig10_dynamic.yaml", "--quiet", "--out", "OUT"],
    "compare": ["compare", "--suite", "examples/suites/dynamic100.yaml", "--episodes", "4",
                "--controllers", "pid_apf,los_pid", "--trajectories", "0", "--out", "OUT"],
    "shard0": ["compare", "--suite", "examples/suites/dynamic100.yaml", "--episodes", "4",
               "--controllers", "pid_apf,los_pid", "--shard", "0/2", "--out", "OUT"],
    "shard1": ["compare", "--suite", "examples/suites/dynamic100.yaml", "--episodes", "4",
               "--controllers", "pid_apf,los_pid", "--shard", "1/2", "--out", "OUT"],
    "data.h5": ["collect", "--suite", "examples/suites/dynamic100.yaml", "--controllers", "pid_apf,sac",
                "--episodes", "2", "--out", "OUT"],
    "a.h5": ["collect", "--suite", "examples/suites/dynamic100.yaml", "--controllers", "pid_apf,sac",
             "--episodes", "4", "--shard", "0/2", "--out", "OUT"],
    "b.h5": ["collect", "--suite", "examples/suites/dynamic100.yaml", "--controllers", "pid_apf,sac",
             "--episodes", "4", "--shard", "1/2", "--out", "OUT"],
}


def make_train_run(path):
    os.makedirs(path, exist_ok=True)
    for name in ("train.csv", "eval.csv"):
        shutil.copy(os.path.join("models/sac", name), path)


def make_seabed_csv(path):
    with open(path, "w") as f:
        f.write("north,east,elevation\n")
        for i in range(11):
            for j in range(11):
                f.write(f"{2 * i},{2 * j},-15\n")


PY_FIXTURES = {"train_run": make_train_run, "seabed.csv": make_seabed_csv}

# Exit codes that are an outcome the command documents, not a failure (docs/outputs.md): run's
# episode ended without success (4) by the flight itself, plan found no exact plan for a leg (5).
OUTCOMES = {"run": (4, re.compile(r": (collision|timeout|diverged)\b")), "plan": (5, re.compile(r""))}

# Subcommands that train (long by nature), and the cost model of flights for the others.
TRAINING = {"train-sac", "train-offline", "train-cql", "train-iql", "train-bc", "sweep"}
# Seconds per episode on the sphere suites, one core (a select flies several controllers at once),
# and per episode and controller in worlds of walls, pillars, boxes, seabeds, harbours.
FLIGHT_SECONDS = {"los_pid": 0.001, "pid_apf": 0.001, "sac": 0.0025, "cql_single": 0.0025,
                  "iql": 0.0025, "policy": 0.0025}
FLIGHT_SECONDS_DEFAULT = 0.008
WORLD_FLIGHT_SECONDS = 0.3
LONG_EPISODES = 1000  # a compare of this many tasks is long, whatever its controllers
STARTUP_SECONDS = 0.7
FAMILY_KEYS = re.compile(r"^\s*(walls|pillars|boxes|seabed|harbour|cylinders|map_files)\s*:", re.M)

COMMAND_START = re.compile(
    r"^(?:[A-Za-z_]\w*=\S*\s+)*(?:build/|auvnav\b|\./|scripts/|apps/plot/|/usr/bin/python3\b|python3\b|"
    r"cmake\b|mpirun\b|srun\b|bench/|/opt/|for\s+\w+\s+in\b|\$\{?[A-Za-z_])|^[A-Za-z_]\w*=\S*$")
PLACEHOLDER = re.compile(r"(?<![A-Za-z0-9_$])[A-Z][A-Z0-9_]*(?![A-Za-z0-9_])")
SHELL_VAR = re.compile(r"\$\{(\w+)\}|\$(\w+)")
PATHLIKE = re.compile(r"/|\.(ya?ml|h5|pt|csv|bt|ot|so|json|py|sh|log|db)(#\d+)?$")
ALTERNATIVES = re.compile(r"^[\w.-]+(\|[\w.-]+)+$")


# ---------------------------------------------------------------- reading the documents


def strip_comment(text):
    """The line without a shell comment (a # that starts a word, outside quotes)."""
    quote = None
    for i, c in enumerate(text):
        if quote:
            if c == quote:
                quote = None
        elif c in "'\"":
            quote = c
        elif c == "#" and (i == 0 or text[i - 1].isspace()):
            return text[:i].rstrip()
    return text.rstrip()


def split_outside_quotes(text, separators):
    """text split at any of separators (strings), outside quotes and [brackets]."""
    parts, start, quote, depth, i = [], 0, None, 0, 0
    while i < len(text):
        c = text[i]
        if quote:
            if c == quote:
                quote = None
        elif c in "'\"":
            quote = c
        elif c == "[":
            depth += 1
        elif c == "]":
            depth = max(0, depth - 1)
        elif depth == 0:
            for sep in separators:
                if text.startswith(sep, i):
                    parts.append(text[start:i])
                    start = i + len(sep)
                    i = start - 1
                    break
        i += 1
    parts.append(text[start:])
    return [p.strip() for p in parts]


class Block:
    def __init__(self, path, kind, lines, context):
        self.path, self.kind, self.lines, self.context = path, kind, lines, context


def paragraph_around(lines, first, last):
    """The prose paragraphs just before line index first and just after line index last."""
    before, i = [], first - 1
    while i >= 0 and not lines[i].strip():
        i -= 1
    while i >= 0 and lines[i].strip():
        before.append(lines[i])
        i -= 1
    after, i = [], last + 1
    while i < len(lines) and not lines[i].strip():
        i += 1
    while i < len(lines) and lines[i].strip():
        after.append(lines[i])
        i += 1
    return "\n".join(reversed(before)) + "\n" + "\n".join(after)


def read_blocks(path):
    """The command blocks of one Markdown file: Block(kind 'sh' | 'console', [(line, text)])."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    blocks, i = [], 0
    while i < len(lines):
        line = lines[i]
        fence = re.match(r"^\s*```\s*(\w*)", line)
        if fence:
            lang, body, j = fence.group(1), [], i + 1
            while j < len(lines) and not lines[j].strip().startswith("```"):
                body.append((j + 1, lines[j]))
                j += 1
            if lang in ("sh", "bash", "shell"):
                blocks.append(Block(path, "sh", body, paragraph_around(lines, i, j)))
            elif lang in ("", "console"):
                if any(t.startswith("$ ") for _, t in body):
                    blocks.append(Block(path, "console", body, paragraph_around(lines, i, j)))
                else:
                    first = next((t.strip() for _, t in body if t.strip()), "")
                    if COMMAND_START.match(first):
                        blocks.append(Block(path, "sh", body, paragraph_around(lines, i, j)))
            i = j + 1
            continue
        if line.startswith("    ") and (i == 0 or not lines[i - 1].strip()):
            body, j = [], i
            while j < len(lines) and (lines[j].startswith("    ") or (
                    not lines[j].strip() and j + 1 < len(lines) and lines[j + 1].startswith("    "))):
                body.append((j + 1, lines[j][4:]))
                j += 1
            first = next((t.strip() for _, t in body if t.strip() and not t.strip().startswith("#")), "")
            if COMMAND_START.match(first):
                blocks.append(Block(path, "sh", body, paragraph_around(lines, i, j - 1)))
            i = j
            continue
        i += 1
    return blocks


def logical_lines(block):
    """(line, text) of the block's commands: continuations joined, comments and output dropped."""
    out, pending, start = [], None, 0
    for number, text in block.lines:
        # A synopsis goes on, indented, with [optional groups] or options: part of the line before.
        if (pending is None and out and block.kind == "sh" and text[:1].isspace()
                and text.strip()[:1] in ("[", "-")):
            start, line = out.pop()
            pending = line + " "
            text = text.strip()
        elif pending is None:
            if block.kind == "console":
                if not text.startswith("$ "):
                    continue
                text = text[2:]
            start, pending = number, ""
        stripped = text.rstrip()
        if stripped.endswith("\\"):
            pending += stripped[:-1] + " "
            continue
        pending += stripped
        line = strip_comment(pending).strip()
        if line and not line.startswith("#"):
            out.append((start, line))
        pending = None
    return out


def parse_statements(logical):
    """A tree of statements: (line, text) or {'var', 'words', 'body', 'line'} for a for loop."""
    root, stack = [], []
    current = root
    for number, text in logical:
        for stmt in split_outside_quotes(text, [";", "&&", "||"]):
            if not stmt:
                continue
            loop = re.match(r"^for\s+(\w+)\s+in\s+(.*)$", stmt)
            if loop:
                node = {"var": loop.group(1), "words": loop.group(2).split(), "body": [], "line": number}
                current.append(node)
                stack.append(current)
                current = node["body"]
                continue
            if stmt == "done":
                current = stack.pop() if stack else root
                continue
            if stmt == "do":
                continue
            if stmt.startswith("do "):
                stmt = stmt[3:].strip()
            current.append((number, stmt))
    return root


def substitute_vars(text, variables):
    return SHELL_VAR.sub(lambda m: variables.get(m.group(1) or m.group(2), m.group(0)), text)


def expand(nodes, variables, file_vars):
    """Concrete statements: (line, template text, text with variables and loop words set)."""
    for node in nodes:
        if isinstance(node, dict):
            words = []
            for word in node["words"]:
                word = substitute_vars(word, {**file_vars, **variables})
                words += sorted(glob.glob(word)) if any(c in word for c in "*?[") else [word]
            for word in words:
                yield from expand(node["body"], {**variables, node["var"]: word}, file_vars)
        else:
            number, text = node
            assign = re.match(r"^([A-Za-z_]\w*)=(\S*)$", text)
            if assign and not variables:
                file_vars[assign.group(1)] = substitute_vars(assign.group(2), file_vars)
                continue
            yield number, text, substitute_vars(text, {**file_vars, **variables})


# ---------------------------------------------------------------- the program's own account


class Auvnav:
    """What the program says of itself: its subcommands, their options, its controllers."""

    def __init__(self, binary, jobs):
        self.binary = binary
        self.pool = concurrent.futures.ThreadPoolExecutor(max_workers=max(1, jobs))
        self.helps = {}
        self.lock = threading.Lock()
        listing = self.pool.submit(subprocess.run, [binary, "controllers"], capture_output=True, text=True)
        top = self.prefetch(()).result()
        if top.returncode != 0:
            sys.exit(f"check_doc_commands: {binary} --help failed ({top.returncode}): {top.stderr.strip()}")
        self.subcommands = set(self.section(top.stdout, "Subcommands"))
        # The registry's controllers: the names `auvnav controllers` lists, two spaces in.
        self.controllers = set(re.findall(r"^  ([a-z_]\w*)\s", listing.result().stdout, re.M))
        if not self.controllers:
            sys.exit(f"check_doc_commands: {binary} controllers lists no controllers")

    def prefetch(self, words):
        with self.lock:
            if words not in self.helps:
                self.helps[words] = self.pool.submit(
                    subprocess.run, [self.binary, *words, "--help"], capture_output=True, text=True)
            return self.helps[words]

    def help(self, words):
        return self.prefetch(tuple(words)).result().stdout

    def nested(self, sub):
        """The subcommands of sub (dataset info, map build, ...), or None."""
        text = self.help((sub,))
        return set(self.section(text, "Subcommands")) if "Subcommands:" in text else None

    @staticmethod
    def section(text, title):
        names, inside = [], False
        for line in text.split("\n"):
            if line.startswith(title + ":"):
                inside = True
                continue
            if inside:
                if line and not line.startswith(" "):
                    break
                m = re.match(r"^  (\S+)\s", line)
                if m:
                    names.append(m.group(1))
        return names

    def options(self, words):
        text = self.help(words)
        return set(re.findall(r"^\s+(?:-\w,)?(--[A-Za-z0-9][\w-]*)", text, re.M))

    def out_is_optional(self, words):
        m = re.search(r"^\s+--out\b(.*)$", self.help(words), re.M)
        return bool(m) and "REQUIRED" not in m.group(1)


# ---------------------------------------------------------------- planning


class Command:
    """One command of a document (a template: a loop body or a synopsis is one command)."""

    def __init__(self, path, line, text):
        self.path, self.line, self.text = path, line, text
        self.mode = None  # "run", "checked", "skipped"
        self.reason = ""
        self.problems = []  # static failures
        self.jobs = []
        self.notes = []

    @property
    def where(self):
        return f"{self.path}:{self.line}"


class Job:
    def __init__(self, name, argv, env=None, deps=(), prepare=None, timeout=180):
        self.name, self.argv, self.env = name, argv, env or {}
        self.deps, self.prepare, self.timeout = list(deps), prepare, timeout
        self.future = None
        self.ok, self.output, self.seconds, self.note = None, "", 0.0, ""


class Planner:
    def __init__(self, auvnav, source, scratch, max_seconds):
        self.auvnav, self.source, self.scratch, self.max_seconds = auvnav, source, scratch, max_seconds
        self.bin_dir = os.path.dirname(os.path.abspath(auvnav.binary))
        self.build_dir = os.path.dirname(self.bin_dir)
        self.fixtures = {}
        self.by_key = {}
        self.documented_outs = {}  # normalised --out value -> "file:line"
        self.git_cache = {}
        self.have_git = None
        self.counter = 0
        self.spec_uses = {}  # controller spec with parameters -> commands, not run, that name it

    # --- fixtures

    def fixture(self, name):
        if name in self.fixtures:
            return self.fixtures[name]
        path = os.path.join(self.scratch, "fixtures", name)
        if name in PY_FIXTURES:
            job = Job(f"fixture {name}", None, prepare=lambda p=path, f=PY_FIXTURES[name]: f(p))
        else:
            argv = [self.auvnav.binary] + [path if a == "OUT" else a for a in FIXTURES[name]]
            job = Job(f"fixture {name}", argv)
        job.path = path
        self.fixtures[name] = job
        return job

    # --- files

    def in_git(self, path, context):
        """The commit named in context at which path exists; True in a source tree without git."""
        if self.have_git is None:
            r = subprocess.run(["git", "-C", self.source, "rev-parse", "--git-dir"], capture_output=True)
            self.have_git = r.returncode == 0
        if not self.have_git:
            return "a commit (not checked: no git here)" if re.search(r"\b[0-9a-f]{7,40}\b", context) else None
        for commit in dict.fromkeys(re.findall(r"\b[0-9a-f]{7,40}\b", context)):
            key = (commit, path)
            if key not in self.git_cache:
                r = subprocess.run(["git", "-C", self.source, "cat-file", "-e", f"{commit}:{path}"],
                                   capture_output=True)
                self.git_cache[key] = r.returncode == 0
            if self.git_cache[key]:
                return commit
        return None

    def repo_path(self, token):
        token = re.sub(r"#\d+$", "", token)
        if token.startswith("/opt/auvnav/share/auvnav/"):
            return token[len("/opt/auvnav/share/auvnav/"):]
        if token == "/opt/auvnav/bin/auvnav":
            return self.auvnav.binary
        if token.startswith("build/release/"):
            return os.path.join(self.build_dir, token[len("build/release/"):])
        return token

    def check_path(self, token, cmd, context):
        """None if the file the token names is there (or made by a documented command), else why not."""
        if PLACEHOLDER.search(token) or "$" in token or any(token == w for _, w, _ in PLACEHOLDERS):
            return None
        path = self.repo_path(token)
        if glob.glob(path) if any(c in path for c in "*?[") else os.path.exists(path):
            return None
        norm = os.path.normpath(path)
        for out, where in self.documented_outs.items():
            if norm == out or norm.startswith(out + "/"):
                cmd.notes.append(f"{token}: written by the command at {where}")
                return None
        commit = self.in_git(norm, context)
        if commit:
            cmd.notes.append(f"{token}: in git at {commit}")
            return None
        return f"no such file: {token}"

    # --- one auvnav command line

    def auvnav_words(self, tokens):
        """(subcommand words, rest) of an auvnav command line, or (None, why not)."""
        if not tokens:
            return (), []
        sub = tokens[0]
        if sub in ("-h", "--help"):
            return (), tokens
        if sub not in self.auvnav.subcommands:
            return None, f"no subcommand '{sub}' (auvnav --help)"
        nested = self.auvnav.nested(sub)
        if nested is not None:
            if len(tokens) < 2 or tokens[1] not in nested:
                word = tokens[1] if len(tokens) > 1 else ""
                return None, f"no subcommand '{sub} {word}' (auvnav {sub} --help)"
            return (sub, tokens[1]), tokens[2:]
        return (sub,), tokens[1:]

    def static_check(self, cmd, words, rest, optional_tokens, context):
        problems = []
        known = self.auvnav.options(words)
        label = " ".join(words)
        for tok in rest + optional_tokens:
            if tok.startswith("--"):
                opt = tok.split("=", 1)[0]
                if opt not in known:
                    problems.append(f"auvnav {label} has no option {opt}")
        all_tokens = rest + optional_tokens
        plugin = "--plugin" in all_tokens
        for i, tok in enumerate(all_tokens):
            prev = all_tokens[i - 1] if i else ""
            if prev in ("--controller", "--controllers") and not plugin:
                for spec in tok.split(","):
                    problems += self.check_controller(spec, cmd, context)
            elif prev in ("--out", "--shard", "--set") or tok.startswith("-"):
                continue
            elif PATHLIKE.search(tok) and "=" not in tok and ":" not in tok and not re.match(r"^\d+/\d+$", tok):
                why = self.check_path(tok, cmd, context)
                if why:
                    problems.append(why)
        return problems

    def check_controller(self, spec, cmd, context):
        if PLACEHOLDER.search(spec) or "$" in spec:
            return []
        name, *params = spec.split(":")
        problems = []
        if name not in self.auvnav.controllers:
            problems.append(f"no controller '{name}' (auvnav controllers)")
        for param in params:
            key, _, value = param.partition("=")
            if key in ("model", "critics"):
                for p in value.split("+"):
                    why = self.check_path(p, cmd, context)
                    if why:
                        problems.append(f"{spec}: {why}")
            elif key == "among":
                for member in value.split("+"):
                    if member.split(":")[0] not in self.auvnav.controllers:
                        problems.append(f"{spec}: no controller '{member}'")
        return problems

    @staticmethod
    def controller_specs(tokens):
        specs = []
        for i, tok in enumerate(tokens[1:], 1):
            if tokens[i - 1] in ("--controller", "--controllers") and "--plugin" not in tokens:
                specs += [s for s in tok.split(",") if ":" in s and not PLACEHOLDER.search(s) and "$" not in s]
        return specs

    def spec_uses_add(self, cmd, specs):
        for spec in specs:
            self.spec_uses.setdefault(spec, [])
            if cmd not in self.spec_uses[spec]:
                self.spec_uses[spec].append(cmd)

    def spec_job(self):
        """A job flying, once, every controller with parameters that only a command not run names."""
        specs = sorted(self.spec_uses)
        if not specs:
            return None
        out = os.path.join(self.scratch, "runs", "controller_specs")
        base = [self.auvnav.binary, "compare", "--suite", "examples/suites/dynamic100.yaml", "--episodes", "1"]

        def fly(env):
            job.bad = {}
            r = subprocess.run(base + ["--controllers", ",".join(specs), "--out", out], env=env,
                               capture_output=True, text=True)
            if r.returncode == 0:
                return True, r.stdout
            for spec in specs:  # which of them?
                r = subprocess.run(base + ["--controllers", spec, "--out", out + "_one"], env=env,
                                   capture_output=True, text=True)
                if r.returncode != 0:
                    job.bad[spec] = (r.stdout + r.stderr).strip()
            return True, ""

        job = Job("controller specs", None)
        job.func, job.bad = fly, {}
        return job

    def estimate(self, words, rest):
        """Seconds a compare, collect or evaluate takes, roughly, or 0 for the quick subcommands."""
        sub = words[0] if words else ""
        if sub not in ("compare", "collect", "evaluate"):
            return 0.0

        def value(opt):
            for i, tok in enumerate(rest):
                if tok == opt and i + 1 < len(rest):
                    return rest[i + 1]
                if tok.startswith(opt + "="):
                    return tok.split("=", 1)[1]
            return None

        episodes, worlds = value("--episodes"), False
        suite = value("--suite")
        if suite and os.path.exists(suite):
            with open(suite) as f:
                text = f.read()
            worlds = bool(FAMILY_KEYS.search(text))
            if episodes is None:
                m = re.search(r"^episodes:\s*(\d+)", text, re.M)
                episodes = m.group(1) if m else "100"
        if "--missions" in rest:
            i, files = rest.index("--missions") + 1, 0
            while i < len(rest) and not rest[i].startswith("-"):
                files += len(glob.glob(os.path.join(rest[i], "*.yaml"))) if os.path.isdir(rest[i]) else 1
                i += 1
            episodes, worlds = str(files), True
        episodes = int(episodes) if episodes and episodes.isdigit() else 100
        if episodes >= LONG_EPISODES:
            return float("inf")
        names = value("--controllers") or value("--controller")
        names = names.split(",") if names else (["pid_apf", "ompl_los", "los_pid"] if sub == "compare" else
                                                 ["pid_apf"] if sub == "collect" else ["policy"])
        if worlds:
            return STARTUP_SECONDS + episodes * len(names) * WORLD_FLIGHT_SECONDS
        per = sum(FLIGHT_SECONDS.get(n.split(":")[0], FLIGHT_SECONDS_DEFAULT) for n in names)
        return STARTUP_SECONDS + episodes * per

    # --- a whole document

    def plan_file(self, path, statements, out_map):
        """Commands of one document; out_map: names its commands wrote -> (scratch path, job)."""
        commands = {}
        for block, number, template, text in statements:
            key = (number, template)
            cmd = commands.get(key)
            if cmd is None:
                cmd = commands[key] = Command(path, number, template)
            self.plan_statement(cmd, block, text, out_map)
        return list(commands.values())

    def plan_statement(self, cmd, block, text, out_map):
        parts = split_outside_quotes(text, [" | "])
        first_words = None
        for part in parts:
            optional = re.findall(r"\[[^\[\]]*\](?:\.\.\.)?", part)
            while True:  # nested groups: innermost first
                reduced = re.sub(r"\[[^\[\]]*\](?:\.\.\.)?", " ", part)
                if reduced == part:
                    break
                part = reduced
            try:
                tokens = shlex.split(part)
                optional_tokens = shlex.split(" ".join(g.strip("[].") for g in optional))
            except ValueError as e:
                cmd.problems.append(f"cannot read the command: {e}")
                return
            tokens = [t[:-3] if t.endswith("...") and t != "..." else t for t in tokens if t != "..."]
            optional_tokens = [t[:-3] if t.endswith("...") else t for t in optional_tokens]
            if first_words is None:
                first_words = tokens
            elif tokens and tokens[0] in self.auvnav.subcommands:
                prog = self.program_prefix(first_words)
                tokens = prog + tokens
            else:
                break  # a pipe into another program: the first part is the command
            for variant in self.alternatives(tokens):
                self.plan_tokens(cmd, block, variant, optional_tokens, out_map)

    @staticmethod
    def alternatives(tokens):
        choices = [t.split("|") if ALTERNATIVES.match(t) else [t] for t in tokens]
        return [list(v) for v in itertools.product(*choices)]

    def program_prefix(self, tokens):
        for i, tok in enumerate(tokens):
            if os.path.basename(tok) == "auvnav":
                return tokens[: i + 1]
        return tokens[:1]

    def set_mode(self, cmd, mode, reason=""):
        rank = {None: -1, "run": 0, "checked": 1, "skipped": 2}
        if rank[mode] > rank[cmd.mode]:
            cmd.mode, cmd.reason = mode, reason
        elif mode == cmd.mode and reason and reason not in cmd.reason:
            cmd.reason = (cmd.reason + "; " + reason).strip("; ")

    def plan_tokens(self, cmd, block, tokens, optional_tokens, out_map):
        env = {}
        while tokens and re.match(r"^[A-Za-z_]\w*=", tokens[0]):
            k, _, v = tokens.pop(0).partition("=")
            env[k] = v
        launcher = None
        if tokens and tokens[0] in ("mpirun", "mpiexec", "srun"):
            launcher = tokens.pop(0)
            while tokens and tokens[0].startswith("-"):
                opt = tokens.pop(0)
                if opt in ("-n", "-np", "-N", "-c", "--host", "-H", "--hostfile", "--map-by") and tokens:
                    tokens.pop(0)
        if not tokens:
            return
        prog, args = tokens[0], tokens[1:]
        context = block.context
        if prog in ("set", "true", "export", "exit"):
            return
        if prog in ("module",):
            self.set_mode(cmd, "skipped", "a site's environment command")
            return
        if os.path.basename(prog) == "auvnav":
            self.plan_auvnav(cmd, prog, args, optional_tokens, env, launcher, context, out_map)
            return
        if prog == "cmake":
            self.set_mode(cmd, "skipped", "an install or a build: not run" if "--install" in args else
                          "a build: not run")
            return
        if prog.startswith("build/release/bin/"):
            path = self.repo_path(prog)
            if os.path.exists(path):
                self.set_mode(cmd, "checked", f"a benchmark: {os.path.basename(prog)} exists")
            else:
                self.set_mode(cmd, "skipped", f"{os.path.basename(prog)} is not built here")
            return
        if prog in ("python3", "/usr/bin/python3") and args and args[0].startswith("-"):
            self.set_mode(cmd, "skipped", f"{prog} {args[0]}: not a script of the project")
            return
        if prog in ("python3", "/usr/bin/python3") and args:
            script, args = args[0], args[1:]
            argv_prog = [prog, script]
        elif prog.startswith("apps/plot/"):
            script, argv_prog = prog, [prog]
        elif prog.startswith(("./scripts/", "scripts/", "bench/")):
            path = prog[2:] if prog.startswith("./") else prog
            if not os.path.isfile(path):
                cmd.problems.append(f"no such script: {prog}")
            elif not os.access(path, os.X_OK):
                cmd.problems.append(f"{prog} is not executable")
            for tok in args:
                if PATHLIKE.search(tok):
                    why = self.check_path(tok, cmd, context)
                    if why:
                        cmd.problems.append(why)
            self.set_mode(cmd, "checked", "a project script (builds, installs or runs long): exists")
            return
        else:
            if shutil.which(prog):
                self.set_mode(cmd, "checked", f"{prog}: on PATH, not run (needs earlier output)")
            else:
                self.set_mode(cmd, "skipped", f"{prog}: not installed here")
            return
        # A plotting script: run it on the files it names.
        if not os.path.isfile(script):
            cmd.problems.append(f"no such script: {script}")
            return
        if prog == script and not os.access(script, os.X_OK):
            cmd.problems.append(f"{script} is not executable")
            return
        job_args, deps, prepare, why, outs = self.resolve_inputs(cmd, args, out_map)
        if why:
            self.set_mode(cmd, "skipped", why)
            return
        self.add_job(cmd, argv_prog + job_args, env, deps, prepare, outs, out_map)

    def plan_auvnav(self, cmd, prog, args, optional_tokens, env, launcher, context, out_map):
        words, rest = self.auvnav_words(args)
        if words is None:
            cmd.problems.append(rest)
            return
        cmd.problems += self.static_check(cmd, words, rest, optional_tokens, context)
        specs = self.controller_specs(rest)
        if launcher or prog.startswith("/opt/") or (words and words[0] in TRAINING):
            self.spec_uses_add(cmd, specs)
        if launcher:
            self.set_mode(cmd, "checked", f"an {launcher} launch: never run here")
            return
        if prog.startswith("/opt/"):
            self.set_mode(cmd, "checked", "an installed tree: options and files checked in the source tree")
            return
        sub = words[0] if words else ""
        if sub in TRAINING:
            self.set_mode(cmd, "checked", "training: long")
            return
        if sub == "plan" and "--benchmark" in rest:
            self.set_mode(cmd, "checked", "a planner benchmark: long")
            return
        job_args, deps, prepare, why, outs = self.resolve_inputs(cmd, rest, out_map)
        if why:
            self.set_mode(cmd, "skipped", why)
            return
        seconds = self.estimate(words, job_args)
        if seconds == float("inf") or seconds > self.max_seconds:
            self.spec_uses_add(cmd, specs)
            self.set_mode(cmd, "checked", f"{LONG_EPISODES} or more tasks: long" if seconds == float("inf")
                          else f"about {seconds:.0f} s of flights: long")
            return
        if words and "--out" not in job_args and self.auvnav.out_is_optional(words):
            new = self.scratch_for(cmd, "out")
            job_args += ["--out", new]
            outs.append((None, new))
            prepare_inputs = prepare

            def prepare():
                prepare_inputs()
                os.makedirs(os.path.dirname(new), exist_ok=True)
        self.add_job(cmd, [self.auvnav.binary, *words, *job_args], env, deps, prepare, outs, out_map)
        cmd.jobs[-1].sub = sub

    def scratch_for(self, cmd, name):
        self.counter += 1
        slug = re.sub(r"[^\w]+", "_", cmd.path.replace(".md", "")).strip("_")
        return os.path.join(self.scratch, "runs", f"{slug}_L{cmd.line}_{self.counter}", name)

    def resolve_inputs(self, cmd, args, out_map):
        """Arguments with --out in scratch, earlier outputs and placeholders set: (args, deps,
        prepare, why not runnable, [(--out as written, its scratch path)])."""
        result, deps, copies, outs = [], [], [], []
        i = 0
        while i < len(args):
            tok, prev = args[i], (args[i - 1] if i else None)
            i += 1
            if prev == "--out":
                new = self.scratch_for(cmd, os.path.basename(tok.rstrip("/")) or "out")
                outs.append((tok, new))
                result.append(new)
                continue
            mapped = self.from_outputs(tok, out_map)
            if mapped:
                new, job = mapped
                result.append(new)
                if job:
                    deps.append(job)
                continue
            replaced = None
            for opt, word, values in PLACEHOLDERS:
                if tok == word and (opt is None or opt == prev):
                    replaced = values
                    break
            if replaced is None:
                if "$" in tok:
                    return None, None, None, f"shell variable in '{tok}'", []
                if PLACEHOLDER.search(tok) and not tok.startswith("-"):
                    return None, None, None, f"placeholder '{tok}' without a value", []
                result.append(tok)
                continue
            for value in replaced:
                if value.startswith("@"):
                    name, _, tail = value[1:].partition("/")
                    name, _, copy = name.partition(":")
                    fixture = self.fixture(name)
                    deps.append(fixture)
                    if copy:
                        target = self.scratch_for(cmd, name)
                        copies.append((fixture.path, target))
                        result.append(os.path.join(target, tail) if tail else target)
                    else:
                        result.append(os.path.join(fixture.path, tail) if tail else fixture.path)
                else:
                    result.append(value)
        def prepare():
            for src, dst in copies:
                if os.path.isdir(src):
                    shutil.copytree(src, dst)
                else:
                    os.makedirs(os.path.dirname(dst), exist_ok=True)
                    shutil.copy(src, dst)
            for _, new in outs:
                os.makedirs(os.path.dirname(new), exist_ok=True)

        return result, deps, prepare, None, outs

    @staticmethod
    def from_outputs(tok, out_map):
        norm = os.path.normpath(tok) if tok and not tok.startswith("-") else None
        if not norm:
            return None
        for name, (new, job) in out_map.items():
            if norm == name:
                return new, job
            if norm.startswith(name + "/"):
                return new + norm[len(name):], job
        return None

    def add_job(self, cmd, argv, env, deps, prepare, outs, out_map):
        runs = os.path.join(self.scratch, "runs")
        key = tuple("<out>" if i and argv[i - 1] == "--out" else
                    re.sub("^" + re.escape(runs) + "/[^/]+/", "<scratch>/", arg) for i, arg in enumerate(argv))
        key = (key, tuple(sorted(env.items())))
        if key in self.by_key:
            first = self.by_key[key]
            job = Job(cmd.where, None, deps=[first])
            job.same_as, job.out_path = first, first.out_path
            cmd.notes.append(f"the same command as {first.name}")
        else:
            job = Job(cmd.where, argv, env, deps, prepare)
            job.out_path = next((new for _, new in outs), None)
            self.by_key[key] = job
        cmd.jobs.append(job)
        self.set_mode(cmd, "run")
        for name, _ in outs:
            if name and not PLACEHOLDER.fullmatch(os.path.basename(name.rstrip("/"))):
                out_map[os.path.normpath(name)] = (job.out_path, job)


# ---------------------------------------------------------------- running


def env_of(base_env, job):
    env = dict(base_env)
    env.update(job.env)
    return env


def run_job(job, source, base_env):
    for dep in job.deps:
        dep.future.result()
        if not dep.ok:
            job.ok, job.output = False, f"needs {dep.name}, which failed"
            return
    if getattr(job, "same_as", None):
        job.ok, job.output, job.seconds = job.same_as.ok, job.same_as.output, 0.0
        return
    start = time.monotonic()
    try:
        if job.prepare:
            job.prepare()
        if getattr(job, "func", None):
            job.ok, job.output = job.func(env_of(base_env, job))
            return
        if job.argv is None:
            job.ok = True
            return
        env = env_of(base_env, job)
        r = subprocess.run(job.argv, cwd=source, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           stdin=subprocess.DEVNULL, text=True, errors="replace", timeout=job.timeout)
        job.ok, job.output = r.returncode == 0, r.stdout
        outcome = OUTCOMES.get(getattr(job, "sub", None))
        if not job.ok and outcome and r.returncode == outcome[0] and outcome[1].search(r.stdout):
            job.ok = True
            line = next((l for l in r.stdout.split("\n") if outcome[1].search(l)), "")
            job.note = f"exit {r.returncode}, a documented outcome: {line.strip()}"
        if not job.ok:
            job.output += f"\n(exit status {r.returncode})"
    except subprocess.TimeoutExpired as e:
        job.ok = False
        job.output = (e.stdout or "") if isinstance(e.stdout, str) else ""
        job.output += f"\n(timed out after {job.timeout} s)"
    except OSError as e:
        job.ok, job.output = False, str(e)
    finally:
        job.seconds = time.monotonic() - start


def shown(argv, source, scratch):
    text = " ".join(shlex.quote(a) for a in argv)
    return text.replace(scratch + "/", "SCRATCH/").replace(source + "/", "")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("auvnav")
    ap.add_argument("source")
    ap.add_argument("scratch")
    ap.add_argument("--jobs", type=int, default=2, help="commands run at once (2)")
    ap.add_argument("--max-seconds", type=float, default=7.0,
                    help="compare/collect/evaluate estimated longer than this are checked only (7)")
    ap.add_argument("--list", action="store_true", help="classify the commands, run nothing")
    ap.add_argument("--only", action="append", help="only these documents (paths from the source folder)")
    ap.add_argument("--verbose", "-v", action="store_true", help="print each job's command line")
    a = ap.parse_args()

    source = os.path.abspath(a.source)
    scratch = os.path.abspath(a.scratch)
    binary = os.path.abspath(a.auvnav)
    os.chdir(source)
    build = os.path.dirname(os.path.dirname(binary))
    if scratch == source or (scratch.startswith(source + "/") and not scratch.startswith(build + "/")):
        sys.exit(f"check_doc_commands: the scratch folder {scratch} must not be in the source tree")
    for sub in ("runs", "fixtures"):
        shutil.rmtree(os.path.join(scratch, sub), ignore_errors=True)
    os.makedirs(os.path.join(scratch, "fixtures"), exist_ok=True)

    if not os.access(binary, os.X_OK):
        sys.exit(f"check_doc_commands: {binary}: not an executable")
    auvnav = Auvnav(binary, a.jobs)
    planner = Planner(auvnav, source, scratch, a.max_seconds)

    files = []
    for pattern in DOCS:
        files += sorted(glob.glob(pattern))
    if a.only:
        files = [f for f in files if f in a.only]

    # Pass 1: every statement, and every --out a documented command names.
    per_file = {}
    for path in files:
        file_vars, statements = {}, []
        for block in read_blocks(path):
            tree = parse_statements(logical_lines(block))
            for number, template, text in expand(tree, {}, file_vars):
                statements.append((block, number, template, text))
                try:
                    toks = shlex.split(re.sub(r"\[[^\[\]]*\]", " ", text))
                except ValueError:
                    continue
                for i, tok in enumerate(toks[:-1]):
                    if os.path.basename(tok) == "auvnav" and toks[i + 1] in auvnav.subcommands:
                        auvnav.prefetch((toks[i + 1],))
                        if toks[i + 1] in ("dataset", "map") and i + 2 < len(toks):
                            auvnav.prefetch((toks[i + 1], toks[i + 2]))
                    if tok == "--out" and not PLACEHOLDER.search(toks[i + 1]) and "$" not in toks[i + 1]:
                        planner.documented_outs.setdefault(os.path.normpath(toks[i + 1]), f"{path}:{number}")
        per_file[path] = statements

    # Pass 2: what each command is and the jobs that run it.
    commands = []
    for path in files:
        commands += planner.plan_file(path, per_file[path], {})
    # A statement that is no command (set -e, true) has no mode; one with problems is checked.
    commands = [c for c in commands if c.mode or c.problems]
    for cmd in commands:
        cmd.mode = cmd.mode or "checked"

    spec_job = planner.spec_job()
    jobs = list(planner.fixtures.values()) + [j for c in commands for j in c.jobs] + [spec_job] * bool(spec_job)
    if a.list:
        if spec_job:
            print("flown once, for the commands not run: " + ",".join(sorted(planner.spec_uses)))
        for cmd in commands:
            print(f"{cmd.mode:8} {cmd.where}: {' '.join(cmd.text.split())}" +
                  (f"  [{cmd.reason}]" if cmd.reason else ""))
            for note in cmd.notes:
                print(f"           - {note}")
            for job in cmd.jobs:
                if job.argv:
                    print(f"           $ {shown(job.argv, source, scratch)}")
            for p in cmd.problems:
                print(f"           FAIL {p}")
        return 0

    base_env = dict(os.environ)
    base_env.setdefault("OPENBLAS_NUM_THREADS", "1")
    base_env.setdefault("OMP_NUM_THREADS", "1")
    base_env.setdefault("MPLBACKEND", "Agg")
    start = time.monotonic()
    # Jobs start in document order (fixtures first), so a job's producers have started before it.
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        for job in jobs:
            job.future = pool.submit(run_job, job, source, base_env)
        for job in jobs:
            job.future.result()
    wall = time.monotonic() - start

    failures = []
    counts = {"run": 0, "checked": 0, "skipped": 0}
    for job in planner.fixtures.values():
        if not job.ok:
            failures.append((f"(checker) {job.name}", shown(job.argv or [], source, scratch), job.output))
    if spec_job:
        for spec, why in spec_job.bad.items():
            for cmd in planner.spec_uses[spec]:
                cmd.problems.append(f"controller {spec} does not fly (compare --episodes 1): {why}")
    for cmd in commands:
        counts[cmd.mode] += 1
        failed_jobs = [j for j in cmd.jobs if not j.ok]
        status = "FAIL" if cmd.problems or failed_jobs else "ok"
        detail = f"{len(cmd.jobs)} runs, " if len(cmd.jobs) > 1 else ""
        secs = sum(j.seconds for j in cmd.jobs)
        extra = f" ({detail}{secs:.1f} s)" if cmd.mode == "run" else (f" ({cmd.reason})" if cmd.reason else "")
        text = " ".join(cmd.text.split())
        print(f"{status:4} {cmd.mode:8} {cmd.where}: {text[:120]}{' ...' if len(text) > 120 else ''}{extra}")
        if a.verbose:
            for note in cmd.notes:
                print(f"       - {note}")
            for job in cmd.jobs:
                if job.argv:
                    print(f"       $ {shown(job.argv, source, scratch)}")
                if job.note:
                    print(f"         {job.note}")
        for p in cmd.problems:
            failures.append((cmd.where, cmd.text, p))
        for job in failed_jobs:
            argv = job.argv or getattr(job, "same_as", job).argv or []
            failures.append((cmd.where, shown(argv, source, scratch), job.output))
    failed = len({f[0] for f in failures})
    print(f"\ndocs commands: {len(commands)} in {len(files)} files: {counts['run']} run, "
          f"{counts['checked']} checked only, {counts['skipped']} skipped; {failed} failed "
          f"({len(jobs)} jobs, {wall:.0f} s)")
    for where, text, why in failures:
        tail = "\n".join(why.strip().split("\n")[-12:])
        print(f"\nFAILED {where}: {text}\n  " + tail.replace("\n", "\n  "))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
