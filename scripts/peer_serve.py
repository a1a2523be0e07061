"""The long-lived form of fcv's Python peers (peers/python_peer.hpp run_served_peer_script): `SCRIPT --serve` reads
one request per line on stdin (the script's arguments, tab-separated) and answers each with one status line on
stdout: "0", or "1 MESSAGE" after the message on stderr. Each request runs the script's main() afresh; an empty
line is answered "0" at once (the script has loaded). The server ends at EOF."""
import sys


def serve(name, run):
    for line in sys.stdin:
        if line == '\n':  # an empty request: the script and its imports have loaded (fcv's availability probe)
            sys.stdout.write('0\n')
            sys.stdout.flush()
            continue
        args = line.rstrip('\n').split('\t')
        try:
            status = run(args)
            sys.stdout.write('0\n' if status == 0 else '1 exit %d\n' % status)
        except Exception as e:  # one message per failed request; the server goes on
            msg = ('%s: %s' % (type(e).__name__, e)).replace('\n', ' ')
            print('%s: %s' % (name, msg), file=sys.stderr)
            sys.stdout.write('1 %s\n' % msg)
        sys.stdout.flush()
    return 0
