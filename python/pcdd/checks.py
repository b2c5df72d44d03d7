"""What a check script does when a check fails, and strict edits of the case files it copies."""
import sys


def fail(message):
    """The check failed: say so (ctest shows the output) and stop with exit code 1."""
    print("FAIL: " + message)
    sys.exit(1)


def edit(path, old, new, count=1):
    """Replace `old` by `new` in the file; it must occur exactly `count` times (a case file that
    changed under a test makes the test fail here, naming the text, instead of testing the
    unchanged file)."""
    with open(path) as f:
        text = f.read()
    found = text.count(old)
    if found != count:
        fail(f"{path} has {found} times '{old}', expected {count} (has the case changed?)")
    with open(path, "w") as f:
        f.write(text.replace(old, new))
