# gear-rattle service image: python:3.11-slim, dependencies from the committed uv.lock,
# runs as an unprivileged user, uvicorn on 0.0.0.0:8000, /healthz as the health check.
#   docker build -t gear-rattle . && docker run --rm -p 8000:8000 gear-rattle
FROM python:3.11-slim

ENV PYTHONDONTWRITEBYTECODE=1 \
    PYTHONUNBUFFERED=1 \
    UV_COMPILE_BYTECODE=1 \
    UV_LINK_MODE=copy \
    UV_PROJECT_ENVIRONMENT=/opt/venv \
    PATH=/opt/venv/bin:$PATH

RUN pip install --no-cache-dir uv

WORKDIR /srv
# dependencies first (cached layer), then the code
COPY pyproject.toml uv.lock README.md ./
RUN uv sync --frozen --no-dev --no-install-project
COPY solver ./solver
COPY app ./app
COPY openapi ./openapi
RUN uv sync --frozen --no-dev --no-editable

# compile the solver's numba kernels into the image (~25 s here instead of in first requests)
ENV NUMBA_CACHE_DIR=/opt/numba-cache
RUN useradd --create-home --uid 10001 gear \
    && mkdir -p "$NUMBA_CACHE_DIR" && chown gear "$NUMBA_CACHE_DIR"
USER gear
RUN python -m solver.warmup
WORKDIR /home/gear
ENV GEAR_RATTLE_HOST=0.0.0.0 \
    GEAR_RATTLE_PORT=8000 \
    GEAR_RATTLE_DB_PATH=/home/gear/gear_rattle.sqlite3

EXPOSE 8000
HEALTHCHECK --interval=30s --timeout=5s --start-period=20s --retries=3 \
    CMD ["python", "-c", "import sys, urllib.request; sys.exit(urllib.request.urlopen('http://127.0.0.1:8000/healthz', timeout=4).status != 200)"]
CMD ["uvicorn", "app.main:app", "--host", "0.0.0.0", "--port", "8000", "--proxy-headers"]
