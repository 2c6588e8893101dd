#!/usr/bin/env python3
"""The documentation's promises, checked: README.md, docs/ and
config/FORMATS.md.

- every relative link and every repository path named in `code` resolves,
  inside the repository;
- no file of the repository names a document that is not in it;
- every command (a line of a ```sh block, or inline code that starts with a
  command) runs a tool or script of the project whose --help lists each
  --flag used, or a Debian tool that docs/install.md says to install
  ("Debian tools the docs use"), or the shell's own;
- README.md is a front page of at most 250 lines, and each headline figure
  (a link to docs/results/ in its "Results" section) is found verbatim on
  the page it links.

    tests/docs/check_docs.py BUILD_DIR [--root DIR] [--as REL=FILE ...]

--as reads REL's text from FILE (a test's altered copy). Prints each
failure as FILE:LINE: what, and exits 1; exits 0 when there is none.
"""
import argparse
import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

README_CAP = 250
# Documents that live outside the repository, which a clone does not have
# (split so that this file does not name them itself).
FOREIGN_DOCS = [re.compile(p) for p in (
    r"\.\./" + "shared", r"(?<![\w-])" + "shared/", r"(?<![\w-])" + "DESIGN" + r"\.md",
    r"(?<![\w-])" + "vehicle" + r"\.md", r"(?<![\w-])" + "toolchain" + r"\.md")]
# The shell's own words: keywords and builtins.
SHELL = {"for", "do", "done", "if", "then", "else", "fi", "while", "until", "case", "esac",
         "in", "export", "cd", "set", "source", ".", "[", "test", "true", "false", "echo",
         "printf", "read", "wait", "exit", "unset", "local", "trap", "kill", "time", "{", "}",
         "(", ")", "!", "exec", "shift", "bash", "sh"}
PREFIXES = {"sudo", "env", "time", "exec", "nohup"}
TOP = None  # the repository's top-level entries, set in main()
DOCS_GLOBS = ["README.md", "docs/**/*.md", "config/FORMATS.md"]


class Docs:
    def __init__(self, root, build, overrides):
        self.root = root
        self.build = build
        self.overrides = overrides
        self.failures = []
        self.help_cache = {}
        self.debian = set()

    def text(self, rel):
        if rel in self.overrides:
            return Path(self.overrides[rel]).read_text()
        return (self.root / rel).read_text()

    def fail(self, rel, line, what):
        self.failures.append(f"{rel}:{line}: {what}")

    # --- the files ---------------------------------------------------------
    def doc_files(self):
        files = set()
        for pattern in DOCS_GLOBS:
            for f in self.root.glob(pattern):
                files.add(f.relative_to(self.root).as_posix())
        files.update(r for r in self.overrides if r.endswith(".md"))
        return sorted(files)

    def tracked_files(self):
        out = subprocess.run(["git", "-C", str(self.root), "ls-files"], capture_output=True,
                             text=True)
        if out.returncode != 0:  # not a git checkout: every file
            return sorted(p.relative_to(self.root).as_posix() for p in self.root.rglob("*")
                          if p.is_file() and "build" not in p.parts and ".git" not in p.parts)
        return sorted(set(out.stdout.split()) | set(self.overrides))

    # --- checks ------------------------------------------------------------
    def check_foreign_docs(self):
        me = Path(__file__).resolve()
        for rel in self.tracked_files():
            path = self.root / rel
            if rel not in self.overrides and (not path.is_file() or path.resolve() == me):
                continue
            try:
                text = self.text(rel)
            except (UnicodeDecodeError, FileNotFoundError):
                continue
            for number, line in enumerate(text.splitlines(), 1):
                for p in FOREIGN_DOCS:
                    m = p.search(line)
                    if m:
                        self.fail(rel, number, f"names '{m.group(0)}', which is not in the "
                                  "repository (say it in docs/, and link that)")

    def check_section_citations(self):
        """A comment or page that cites a section, as DOC, "Heading" or
        DOC ("Heading"), names a heading DOC has."""
        cite = re.compile(r'((?:docs/[\w./-]+|config/FORMATS|README)\.md|README)(?:,\s*|\s+\()"([^"]+)"')
        headings = {}
        for rel in self.tracked_files():
            try:
                text = self.text(rel)
            except (UnicodeDecodeError, FileNotFoundError, IsADirectoryError):
                continue
            # Comment lines joined, so that a citation may wrap.
            lines = text.splitlines()
            joined, starts = "", []
            for number, line in enumerate(lines, 1):
                starts.append((len(joined), number))
                joined += re.sub(r"^\s*(//+|#+|\*)\s?", "", line) + " "
            for m in cite.finditer(joined):
                doc = m.group(1) if m.group(1).endswith(".md") else "README.md"
                if doc not in headings:
                    try:
                        headings[doc] = [h.replace("`", "").strip().lower() for h in
                                         re.findall(r"^#+ (.*)$", self.text(doc), re.M)]
                    except FileNotFoundError:
                        headings[doc] = None
                number = max(n for offset, n in starts if offset <= m.start())
                wanted = " ".join(m.group(2).split()).lower()
                if headings[doc] is None:
                    self.fail(rel, number, f"cites {doc}, which is not in the repository")
                elif not any(h.startswith(wanted) for h in headings[doc]):
                    self.fail(rel, number, f"cites {doc}, \"{m.group(2)}\": no such heading there")

    def check_links(self, rel, lines):
        here = (self.root / rel).parent
        for number, line in lines:
            for m in re.finditer(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)", line):
                target = m.group(1)
                if re.match(r"[a-z]+:", target) or target.startswith("#"):
                    continue
                path = target.split("#")[0]
                resolved = (here / path).resolve()
                if self.root.resolve() not in resolved.parents and resolved != self.root.resolve():
                    self.fail(rel, number, f"link '{target}' leaves the repository")
                elif not resolved.exists():
                    self.fail(rel, number, f"link '{target}' resolves to nothing")

    def check_paths(self, rel, number, span):
        first = span.split()[0] if span.split() else ""
        if "/" not in first or first.split("/")[0] not in TOP:
            return
        path = first.rstrip("/").rstrip(",.:;")
        if "<" in path or any(part.isupper() for part in path.split("/")):
            return  # a placeholder: components/<law>/, components/NAME
        braces = re.match(r"^(.*)\{([^}]*)\}(.*)$", path)
        if braces:  # components/x.{h,cpp}
            for part in braces.group(2).split(","):
                self.check_paths(rel, number, braces.group(1) + part + braces.group(3))
            return
        if any(c in path for c in "*?["):
            if not list(self.root.glob(path)):
                self.fail(rel, number, f"'{path}' matches no file of the repository")
        elif not (self.root / path).exists():
            self.fail(rel, number, f"'{path}' is no file or folder of the repository")

    # --- commands ----------------------------------------------------------
    def project_tool(self, name):
        for sub in ("components", "tuning", "tests"):
            for p in sorted((self.build / sub).rglob(name)):
                if p.is_file() and os.access(p, os.X_OK):
                    return p
        return None

    def flags_of_tool(self, path):
        if path not in self.help_cache:
            out = subprocess.run([str(path), "--help"], capture_output=True, text=True,
                                 timeout=60)
            self.help_cache[path] = set(re.findall(r"--[a-z0-9][a-z0-9_-]*", out.stdout))
        return self.help_cache[path]

    def flags_of_script(self, path):
        text = path.read_text()
        if "usage_on_help" in text:  # its --help is its opening comment
            help_lines = []
            for line in text.splitlines()[1:]:
                if not line.startswith("#"):
                    break
                help_lines.append(line)
            text = "\n".join(help_lines)
        return set(re.findall(r"--[a-z0-9][a-z0-9_-]*", text))

    def script(self, word):
        if word.startswith("./"):
            word = word[2:]
        if "/" in word and word.split("/")[0] in ("launch", "tests", "idl", "docs"):
            p = self.root / word
            return p if p.is_file() else None
        return None

    def check_command(self, rel, number, words, inline):
        while words and (re.match(r"^[A-Za-z_][A-Za-z0-9_]*=", words[0])
                         or words[0] in PREFIXES):
            words = words[1:]  # VAR=value, sudo, env, ...
            while words and words[0].startswith("-"):
                words = words[1:]
        if not words:
            return
        word = words[0]
        args = words[1:]
        if "--" in args:  # what follows belongs to another program
            args = args[:args.index("--")]
        flags = [a.split("=")[0] for a in args if a.startswith("--") and len(a) > 2]
        if Path(word).name == "hydestoc":  # the launcher: hydestoc SCRIPT ...
            if not args or args[0].startswith("-") or args[0].isupper():
                self.check_flags(rel, number, "hydestoc", flags,
                                 self.flags_of_script(self.root / "launch" / "hydestoc"))
                return
            target = self.root / "launch" / f"{args[0]}.sh"
            if not target.is_file():
                self.fail(rel, number, f"'hydestoc {args[0]}': no launch/{args[0]}.sh")
                return
            self.check_flags(rel, number, f"hydestoc {args[0]}", flags,
                             self.flags_of_script(target))
            return
        script = self.script(word)
        if script:
            self.check_flags(rel, number, word, flags, self.flags_of_script(script))
            return
        if Path(word).name.startswith("hydestoc-"):
            name = Path(word).name
            if re.search(r"[A-Z<]", name):
                return  # a placeholder: hydestoc-NAME
            tool = self.project_tool(name)
            if not tool:
                self.fail(rel, number, f"'{name}' is no tool the build makes")
                return
            self.check_flags(rel, number, name, flags, self.flags_of_tool(tool))
            return
        if "/" in word and word.split("/")[0] in TOP:
            self.fail(rel, number, f"'{word}' is no script of the repository")
            return
        if re.match(r"^/(usr/)?bin/", word):
            word = Path(word).name  # /usr/bin/time: Debian's, by its path
        if word in SHELL or word in self.debian:
            return
        if inline and not shutil.which(word) and word not in KNOWN_FOREIGN:
            return  # inline code that is no command at all
        self.fail(rel, number, f"'{word}' is neither the project's nor a Debian tool that "
                  "docs/install.md lists (\"Debian tools the docs use\")")

    def check_flags(self, rel, number, what, used, known):
        for f in used:
            if f not in known and f != "--help":
                self.fail(rel, number, f"'{what}' has no flag {f} in its --help")

    def commands_of(self, text):
        """Simple commands of a shell line: split at pipes, && , || and ;."""
        try:
            lexer = shlex.shlex(text, posix=True, punctuation_chars=";&|()")
            lexer.whitespace_split = True
            lexer.commenters = "#"
            tokens = list(lexer)
        except ValueError:
            return None
        out, cur = [], []
        for t in tokens:
            if set(t) <= set(";&|()"):
                if cur:
                    out.append(cur)
                cur = []
            else:
                cur.append(t)
        if cur:
            out.append(cur)
        return out

    def check_shell_line(self, rel, number, text, inline):
        commands = self.commands_of(text)
        if commands is None:
            self.fail(rel, number, f"cannot read the command '{text}'")
            return
        for words in commands:
            # $(...) and redirections are the shell's; a word after > is a file
            words = [w for w in words if not re.match(r"^[0-9]*[<>]", w)]
            self.check_command(rel, number, words, inline)

    def check_page(self, rel):
        text = self.text(rel)
        lines = text.splitlines()
        prose = []
        fence = None
        pending, pending_line = "", 0
        for number, line in enumerate(lines, 1):
            m = re.match(r"^\s*(```+|~~~+)\s*([\w+-]*)", line)
            if m:
                if fence is None:
                    fence = m.group(2) or "untagged"
                    if fence == "untagged":
                        self.fail(rel, number, "a fenced block without a language (sh for "
                                  "commands, text for the rest)")
                else:
                    fence = None
                continue
            if fence is None:
                prose.append((number, line))
                continue
            if fence not in ("sh", "bash", "console"):
                continue
            stripped = line.strip()
            if fence == "console":
                if not stripped.startswith("$ "):
                    continue
                stripped = stripped[2:]
            if not pending:
                pending_line = number
            if stripped.endswith("\\"):
                pending += stripped[:-1] + " "
                continue
            pending += stripped
            if pending and not pending.startswith("#"):
                self.check_shell_line(rel, pending_line, pending, inline=False)
            pending = ""
        self.check_links(rel, prose)
        for number, span in inline_spans(prose):
            self.check_paths(rel, number, span)
            first = span.split()[0] if span.split() else ""
            starts_a_command = (Path(first).name.startswith("hydestoc") or self.script(first)
                                or first in self.debian or first in KNOWN_FOREIGN
                                or (" " in span and shutil.which(first)))
            if starts_a_command and not re.match(r"^hydestoc[_:.]", first):
                self.check_shell_line(rel, number, span, inline=True)

    def read_debian_tools(self):
        rel = "docs/install.md"
        try:
            text = self.text(rel)
        except FileNotFoundError:
            self.fail(rel, 0, "missing: it lists the Debian tools the docs may use")
            return
        section = re.search(r"^## Debian tools the docs use\n(.*?)(?=^## |\Z)", text, re.M | re.S)
        if not section:
            self.fail(rel, 0, "no section '## Debian tools the docs use'")
            return
        self.debian = set(re.findall(r"^\|\s*`([^`]+)`\s*\|", section.group(1), re.M))

    def check_readme(self):
        text = self.text("README.md")
        n = len(text.splitlines())
        if n > README_CAP:
            self.fail("README.md", n, f"{n} lines: the front page has at most {README_CAP} "
                      "(move the rest to docs/)")
        results = re.search(r"^## [^\n]*Results[^\n]*\n(.*?)(?=^## |\Z)", text, re.M | re.S)
        if not results:
            self.fail("README.md", 0, "no '## ... Results' section with the headline figures")
            return
        start = text[:results.start(1)].count("\n") + 1
        found = 0
        for offset, line in enumerate(results.group(1).splitlines()):
            if not line.startswith("|"):
                continue  # the figures are the table's
            for m in re.finditer(r"\[([^\]]+)\]\((docs/results/[^)#\s]+)\)", line):
                found += 1
                figure, page = " ".join(m.group(1).replace("\\|", "|").split()), m.group(2)
                try:
                    body = " ".join(self.text(page).split())
                except FileNotFoundError:
                    continue  # check_links names it
                if figure not in body:
                    self.fail("README.md", start + offset,
                              f"headline figure '{figure}' is not on {page}")
        if not found:
            self.fail("README.md", start, "the Results section links no docs/results/ page")

    def run(self):
        self.read_debian_tools()
        self.check_foreign_docs()
        self.check_section_citations()
        for rel in self.doc_files():
            self.check_page(rel)
        self.check_readme()
        return self.failures


def inline_spans(prose):
    """(line, text) of each `code` span of the prose lines, a span that
    goes on over a line break included (the lines of a paragraph are
    joined)."""
    paragraphs, current, last = [], [], None
    for number, line in prose:
        if not line.strip() or (last is not None and number != last + 1):
            if current:
                paragraphs.append(current)
            current = []
        if line.strip():
            current.append((number, line))
        last = number
    if current:
        paragraphs.append(current)
    for paragraph in paragraphs:
        text, starts = "", []
        for number, line in paragraph:
            starts.append((len(text), number))
            text += line.strip() + " "
        for m in re.finditer(r"(?<!`)`([^`]+)`(?!`)", text):
            number = max(n for offset, n in starts if offset <= m.start())
            yield number, " ".join(m.group(1).split())


# Tools this machine may have that are neither the project's nor Debian's.
KNOWN_FOREIGN = {"farm-bench", "farm-studio", "colcon", "ros2", "pip", "pip3", "conda"}


def main(argv):
    global TOP
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build", type=Path, help="the build folder (its tools' --help)")
    parser.add_argument("--root", type=Path, default=Path(__file__).resolve().parents[2])
    parser.add_argument("--as", dest="overrides", action="append", default=[],
                        metavar="REL=FILE")
    a = parser.parse_args(argv[1:])
    overrides = {}
    for o in a.overrides:
        rel, sep, file = o.partition("=")
        if not sep or not Path(file).is_file():
            sys.exit(f"--as {o}: expected REL=FILE with FILE a file")
        overrides[rel] = file
    if not (a.build / "components").is_dir():
        sys.exit(f"{a.build}: not a build folder (no components/): build first")
    TOP = {p.name for p in a.root.iterdir()}
    failures = Docs(a.root, a.build, overrides).run()
    for f in failures:
        print(f)
    if failures:
        print(f"{len(failures)} documentation failure(s)")
        return 1
    print("ok: links, paths, commands and the front page hold")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
