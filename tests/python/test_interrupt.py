"""Long calls release the GIL and stop at Ctrl-C (SIGINT) with KeyboardInterrupt."""

import os
import signal
import subprocess
import sys
import textwrap
import time

SCRIPT = textwrap.dedent("""
    import os, sys, threading, time
    import octamp
    what = sys.argv[1]
    ticks = []
    ticker = threading.Thread(target=lambda: [ticks.append(time.sleep(0.05)) for _ in range(20)], daemon=True)
    print("started", flush=True)
    try:
        if what == "solve":
            ticker.start()
            octamp.solve("pouring", seed=5)
        else:
            octamp.run("stacking", runs=2, problems=25, seed=3, jobs=2, out="batch", echo=False)
    except KeyboardInterrupt:
        try:
            os.waitpid(-1, os.WNOHANG)
            print("a child process is left", flush=True)
        except ChildProcessError:
            pass
        # another thread ran Python while the solve ran: the GIL was released
        print("interrupted", len(ticks), flush=True)
        sys.exit(0)
    print("finished without the interrupt", flush=True)
    sys.exit(1)
""")


def interrupt(what, tmp_path, after):
    script = tmp_path / "interrupted.py"
    script.write_text(SCRIPT)
    p = subprocess.Popen([sys.executable, str(script), what], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         cwd=tmp_path, env=os.environ)
    assert p.stdout.readline().strip() == "started"
    time.sleep(after)
    sent = time.monotonic()
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=60)
    return p.returncode, out, err, time.monotonic() - sent


def test_a_solve_stops_at_sigint_and_other_threads_ran_meanwhile(tmp_path):
    code, out, err, took = interrupt("solve", tmp_path, 3.0)
    assert code == 0, out + err
    words = out.split()
    assert words[0] == "interrupted" and int(words[1]) >= 10
    assert took < 5


def test_a_batch_stops_at_sigint_its_children_ended_and_resumes(tmp_path):
    code, out, err, took = interrupt("run", tmp_path, 4.0)
    assert code == 0, out + err
    assert "a child process is left" not in out and out.startswith("interrupted")
    assert took < 5
    import octamp
    folder = octamp.run("stacking", runs=2, problems=25, seed=3, jobs=2, out=tmp_path / "batch", resume=True, echo=False)
    assert len(octamp.load_batch(folder).problems) == 50
