"""Running the ``fame`` command line inside a test."""

from fame.cli import main


def run(capsys, *argv):
    """Run ``fame ARGV``; return (exit code, stdout, stderr)."""
    try:
        main([str(a) for a in argv])
        code = 0
    except SystemExit as exc:
        code = exc.code
    out = capsys.readouterr()
    return code, out.out, out.err
