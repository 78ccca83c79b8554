# SynopSet server image: Debian 12 build stage + slim runtime stage with Mesa (llvmpipe) for CPU
# rendering through EGL. Build from the repository root:
#   docker build -f deploy/Dockerfile -t synopset .
# Run (datasets mounted read-only; the cache lives in a writable volume):
#   docker run --rm -p 8080:8080 -v /path/to/runs:/data:ro -v synopset-cache:/cache synopset /data/run1
# NVIDIA hosts: install the NVIDIA container toolkit and add `--gpus all`
# (-e NVIDIA_DRIVER_CAPABILITIES=graphics,compute,utility). The toolkit mounts the driver's EGL
# vendor library into the container; the renderer's EGL device platform lists the GPU first and
# uses it, falling back to Mesa's software device when no GPU is visible.

FROM debian:12 AS build
ARG DEBIAN_FRONTEND=noninteractive
RUN apt-get update \
 && apt-get install -y --no-install-recommends \
      build-essential cmake pkg-config ca-certificates \
      libboost-dev nlohmann-json3-dev libspdlog-dev libcli11-dev libfast-float-dev \
      libegl-dev libopengl-dev libglm-dev libturbojpeg0-dev libpng-dev libzstd-dev catch2 \
      libavcodec-dev libavformat-dev libswscale-dev libavutil-dev libfreetype-dev \
 && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY CMakeLists.txt ./
COPY cmake ./cmake
COPY protocol ./protocol
COPY renderer ./renderer
COPY server ./server
RUN cmake -S . -B /build -DCMAKE_BUILD_TYPE=Release -DSYNOPSET_TESTS=OFF \
 && cmake --build /build -j"$(nproc)" --target synopset

FROM debian:12-slim AS runtime
ARG DEBIAN_FRONTEND=noninteractive
RUN apt-get update \
 && apt-get install -y --no-install-recommends \
      libegl1 libopengl0 libegl-mesa0 libgl1-mesa-dri libgbm1 \
      libturbojpeg0 libpng16-16 libzstd1 libspdlog1.10 libfmt9 curl ca-certificates \
      libavcodec59 libavformat59 libswscale6 libavutil57 libfreetype6 fonts-dejavu-core \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --uid 10001 --home-dir /nonexistent --shell /usr/sbin/nologin synopset \
 && mkdir -p /cache /data && chown synopset:synopset /cache
COPY --from=build /build/synopset /usr/local/bin/synopset
COPY web-client /usr/share/synopset/web-client
ENV XDG_CACHE_HOME=/cache
# The server listens on 0.0.0.0 here, so it answers only host names it is told (DNS rebinding):
# docker run -e SYNOPSET_ALLOWED_HOST=lab-server.example,lab-server ... (localhost always works).
ENV SYNOPSET_ALLOWED_HOST=localhost
USER synopset
WORKDIR /usr/share/synopset
VOLUME ["/cache"]
EXPOSE 8080
HEALTHCHECK --interval=30s --timeout=5s --start-period=20s --retries=3 \
  CMD curl -fsS http://127.0.0.1:8080/api/health || exit 1
# The binary's default web root is the build tree's web-client/, which this stage does not have.
ENTRYPOINT ["/usr/local/bin/synopset", "serve", "--host", "0.0.0.0", "--port", "8080", "--cache-dir", "/cache", \
            "--web-root", "/usr/share/synopset/web-client"]
CMD []
