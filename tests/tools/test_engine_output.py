"""Engine output is not always valid UTF-8: LIGGGHTS 3.8 sometimes prints,
after an ERROR line, a "Tip of the day" from a freed temporary (random bytes;
seen in CI, where tools/friction tutorials died with a UnicodeDecodeError on the
cohesion tutorial, and with the stock `liggghts` too). So every Python
subprocess call in tools/, python/, studies/, benchmarks/ and tests/ that decodes its output as
text must say how to treat bytes that do not decode (errors="replace"), and
so must every open() of an engine log. Checked on the syntax tree; the
fixture proves the check finds a strict call."""
import ast
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DIRS = ("tools", "python", "studies", "benchmarks", "tests")
CALLS = {"run", "Popen", "check_output", "check_call", "call"}
failed = 0


def check(ok, what):
    global failed
    failed += not ok
    print(("PASS " if ok else "FAIL ") + what)


def strict_calls(source, name):
    """(line, what) of the subprocess calls that decode text without errors=,
    and of the open() calls of files whose name says 'log' without errors=."""
    out = []
    for node in ast.walk(ast.parse(source, name)):
        if not isinstance(node, ast.Call):
            continue
        kw = {k.arg: k.value for k in node.keywords if k.arg}
        f = node.func
        if isinstance(f, ast.Attribute) and f.attr in CALLS and isinstance(f.value, ast.Name) \
                and f.value.id == "subprocess":
            decodes = any(k in kw and not (isinstance(kw[k], ast.Constant) and not kw[k].value)
                          for k in ("text", "universal_newlines", "encoding"))
            if decodes and "errors" not in kw:
                out.append((node.lineno, f"subprocess.{f.attr} decodes text without errors="))
        elif isinstance(f, ast.Name) and f.id == "open" and node.args:
            target = ast.unparse(node.args[0]).lower()
            mode = ast.unparse(node.args[1]) if len(node.args) > 1 else ast.unparse(kw.get("mode", ast.Constant("r")))
            if "log" in target and "w" not in mode and "a" not in mode and "b" not in mode and "errors" not in kw:
                out.append((node.lineno, f"open({ast.unparse(node.args[0])}) of a log without errors="))
    return out


fixture = ('import subprocess\nsubprocess.run(["liggghts"], text=True)\n'
           'subprocess.run(["liggghts"], text=True, errors="replace")\nopen(log_path).read()\n'
           'open(os.path.join(w, "log.x"), "w")\nsubprocess.run(["x"], text=False)\n')
found = strict_calls(fixture, "fixture")
check([line for line, _ in found] == [2, 4], f"the check finds a strict run and a strict log open in a fixture: {found}")

bad = []
for d in DIRS:
    for dirpath, _, files in os.walk(os.path.join(ROOT, d)):
        for fn in files:
            if fn.endswith(".py"):
                path = os.path.join(dirpath, fn)
                bad += [f"{os.path.relpath(path, ROOT)}:{line}: {what}" for line, what in strict_calls(
                    open(path).read(), path)]
check(not bad, "every text subprocess call and log open says errors=" + "".join("\n  " + b for b in bad))
sys.exit(1 if failed else 0)
