"""/healthz answer times of a server (the pinger of bench_hardening.py): URL SECONDS."""
import httpx, sys, time
B, secs = sys.argv[1], float(sys.argv[2])
lat = []
end = time.time() + secs
with httpx.Client() as c:
    while time.time() < end:
        t = time.perf_counter(); c.get(B + "/healthz", timeout=30); lat.append(time.perf_counter() - t); time.sleep(0.02)
lat.sort()
print("healthz n %d p50 %.4f p99 %.4f max %.4f" % (len(lat), lat[len(lat)//2], lat[int(len(lat)*.99)], lat[-1]))
