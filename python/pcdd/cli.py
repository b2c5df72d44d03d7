"""The command line of a script whose arguments are all positional (the ctest drivers)."""
import argparse
import sys


def positional(doc, *names, argv=None):
    """Parses the arguments NAME (required), NAME? (optional: None if absent) and NAME...
    (the rest, a list) with argparse: --help prints `doc`; a missing or extra argument stops the
    script with the usage and a message naming it. Every argument is a value, also one that
    starts with '-' (a negative number, a lone '-'), unless the first is -h or --help."""
    argv = sys.argv[1:] if argv is None else list(argv)
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    dests = []
    for name in names:
        if name.endswith("..."):
            dest, kw = name[:-3], dict(nargs="*")
        elif name.endswith("?"):
            dest, kw = name[:-1], dict(nargs="?")
        else:
            dest, kw = name, {}
        ap.add_argument(dest, **kw)
        dests.append(dest)
    if argv[:1] not in (["-h"], ["--help"]):
        argv = ["--"] + argv
    ns = ap.parse_args(argv)
    return [getattr(ns, d) for d in dests]
