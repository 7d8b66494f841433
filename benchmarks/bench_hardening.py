"""Memory and /healthz latency while three 10^6-row columnar PLC batches (33 MB bodies, 323 MB
answers) are served at once by a live uvicorn with the default settings (issue 15, items 1 and
10): the server's and each child process' peak RSS, and /healthz answer times measured by a
separate process every 20 ms.

    python3 -m uv run --frozen python benchmarks/bench_hardening.py [PORT] [PING_SECONDS]
"""
import httpx, orjson, os, subprocess, sys, time, threading
from pathlib import Path
REPO = Path(__file__).resolve().parent.parent
PING = Path(__file__).resolve().parent / "_ping.py"
port = int(sys.argv[1]) if len(sys.argv) > 1 else 18770
env = {**os.environ, "GEAR_RATTLE_DB_PATH": f"/tmp/bench_hardening_{port}.sqlite3"}
proc = subprocess.Popen([sys.executable, "-m", "uvicorn", "app.main:app", "--port", str(port), "--log-level", "warning"], env=env, cwd=REPO)
B = f"http://127.0.0.1:{port}"
while True:
    try:
        httpx.get(B + "/healthz"); break
    except httpx.HTTPError: time.sleep(0.2)
def status(pid, key):
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith(key): return int(line.split()[1]) / 1024
def desc(root):
    par = {}
    for d in os.listdir("/proc"):
        if d.isdigit():
            try: par[int(d)] = int(Path(f"/proc/{d}/stat").read_text().rsplit(")",1)[1].split()[1])
            except OSError: pass
    out = []
    for p in par:
        q = p
        while q in par and q > 1 and q != root: q = par[q]
        if q == root and p != root: out.append(p)
    return out
print("idle server RSS MB", status(proc.pid, "VmRSS"))
n = 10**6
cols = {"analysis": "plc", "columns": {"delta": [1e-4]*n, "kappa": [1e3]*n, "beta": [1e-4]*n, "epsilon": [2e-5]*n, "eta": [0.2]*n}}
body = orjson.dumps(cols)
pinger = subprocess.Popen([sys.executable, str(PING), B, sys.argv[2] if len(sys.argv) > 2 else "200"])
def one():
    r = httpx.post(B + "/v1/batch", content=body, headers={"content-type": "application/json"}, timeout=300)
    print("status", r.status_code, len(r.content), flush=True)
t = time.time()
ths = [threading.Thread(target=one) for _ in range(3)]
[x.start() for x in ths]; [x.join() for x in ths]
print("3 concurrent 10^6-row batches in", round(time.time() - t, 1), "s")
pinger.wait()
print("server peak RSS MB", status(proc.pid, "VmHWM"), "now", status(proc.pid, "VmRSS"))
for p in desc(proc.pid):
    try: print("child", p, Path(f"/proc/{p}/cmdline").read_bytes()[:60], "peak MB", status(p, "VmHWM"), "now", status(p, "VmRSS"))
    except OSError: pass
proc.terminate(); proc.wait()
