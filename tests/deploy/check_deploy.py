#!/usr/bin/env python3
"""Static checks of deploy/ (issue 9), registered as CTest tests from tests/deploy/CMakeLists.txt.

    check_deploy.py k8s REPO            YAML parses; Deployment/Service/Ingress key fields
    check_deploy.py dockerfile REPO [BINARY]
                                        stages parse; every COPY source exists; runtime packages
                                        provide the binary's DT_NEEDED libraries (when BINARY given)
    check_deploy.py systemd REPO BINARY systemd-analyze verify on a copy whose ExecStart is BINARY
Exits non-zero with `file: message` lines on the first failing group of checks.
"""
import glob
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile

failures = []


def check(cond, where, message):
    if not cond:
        failures.append(f"{where}: {message}")
    return cond


def finish():
    for f in failures:
        print(f, file=sys.stderr)
    if not failures:
        print("ok")
    sys.exit(1 if failures else 0)


# ----------------------------------------------------------------------------------------- k8s
def check_k8s(repo):
    import yaml

    docs = []
    for path in sorted(glob.glob(os.path.join(repo, "deploy/k8s/*.yaml"))):
        with open(path, encoding="utf-8") as f:
            try:
                docs += [(path, d) for d in yaml.safe_load_all(f) if d is not None]
            except yaml.YAMLError as e:
                check(False, path, f"YAML does not parse: {e}")
    by_kind = {}
    for path, d in docs:
        check(isinstance(d, dict) and "apiVersion" in d and "kind" in d, path, "document without apiVersion/kind")
        by_kind.setdefault(d.get("kind"), []).append((path, d))
    for kind in ("Deployment", "Service", "Ingress"):
        if not check(len(by_kind.get(kind, [])) == 1, "deploy/k8s", f"expected exactly one {kind}"):
            return
    dpath, dep = by_kind["Deployment"][0]
    spec = dep["spec"]
    pod = spec["template"]["spec"]
    labels = spec["template"]["metadata"]["labels"]
    check(spec["selector"]["matchLabels"].items() <= labels.items(), dpath, "selector does not match pod labels")
    check(pod.get("securityContext", {}).get("runAsNonRoot") is True, dpath, "pod must run as non-root")
    containers = pod["containers"]
    check(len(containers) == 1, dpath, "expected one container")
    c = containers[0]
    ports = {p["name"]: p["containerPort"] for p in c.get("ports", [])}
    check(ports.get("http") == 8080, dpath, "container port 'http' must be 8080 (the image's --port)")
    req = c.get("resources", {}).get("requests", {})
    check("cpu" in req and "memory" in req, dpath, "resource requests for cpu and memory are required")
    for probe in ("livenessProbe", "readinessProbe"):
        get = c.get(probe, {}).get("httpGet", {})
        check(get.get("path") == "/api/health", dpath, f"{probe} must GET /api/health")
        check(get.get("port") in ("http", 8080), dpath, f"{probe} must use the http port")
    volumes = {v["name"]: v for v in pod.get("volumes", [])}
    data_mounts = [m for m in c.get("volumeMounts", []) if m.get("mountPath") == "/data"]
    if check(len(data_mounts) == 1, dpath, "datasets must be mounted at /data"):
        m = data_mounts[0]
        check(m.get("readOnly") is True, dpath, "the dataset mount must be readOnly")
        vol = volumes.get(m["name"], {})
        pvc = vol.get("persistentVolumeClaim")
        check(pvc is not None and pvc.get("readOnly") is True, dpath, "the dataset volume must be a read-only PVC")
    check("/data" in c.get("args", []), dpath, "the server must be given the /data dataset directory")
    spath, svc = by_kind["Service"][0]
    check(svc["spec"]["selector"].items() <= labels.items(), spath, "Service selector does not match the pods")
    check(any(p.get("targetPort") in ("http", 8080) for p in svc["spec"]["ports"]), spath, "Service must target http")
    ipath, ing = by_kind["Ingress"][0]
    ann = ing["metadata"].get("annotations", {})
    check(ann.get("nginx.ingress.kubernetes.io/upstream-hash-by") == "$arg_session", ipath,
          "sessions must be routed by upstream-hash-by: $arg_session")
    check(not any("affinity" in k for k in ann), ipath, "no cookie affinity: route by the session parameter")
    args = c.get("args", [])
    allowed = {args[i + 1] for i, a in enumerate(args[:-1]) if a == "--allowed-host"}
    for rule in ing["spec"].get("rules", []):
        if "host" in rule:
            check(rule["host"] in allowed, dpath,
                  f"the Ingress host {rule['host']} must be passed as --allowed-host (else 403 bad_host)")
    backends = [p["backend"]["service"]["name"] for r in ing["spec"]["rules"] for p in r["http"]["paths"]]
    check(backends and all(b == svc["metadata"]["name"] for b in backends), ipath, "Ingress must route to the Service")


# ---------------------------------------------------------------------------------- Dockerfile
def parse_dockerfile(path):
    """Returns [{name, base, instructions: [(KEYWORD, args, line)]}] with continuation lines joined."""
    stages = []
    with open(path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    i = 0
    while i < len(lines):
        start = i + 1
        text = lines[i]
        while text.rstrip().endswith("\\") and i + 1 < len(lines):
            i += 1
            text = text.rstrip()[:-1] + " " + lines[i]
        i += 1
        s = text.strip()
        if not s or s.startswith("#"):
            continue
        keyword, _, args = s.partition(" ")
        keyword = keyword.upper()
        if keyword == "FROM":
            m = re.match(r"(\S+)(?:\s+AS\s+(\S+))?$", args.strip(), re.IGNORECASE)
            check(m is not None, f"{path}:{start}", f"cannot parse FROM {args}")
            stages.append({"base": m.group(1), "name": m.group(2), "instructions": [], "line": start})
        elif check(bool(stages), f"{path}:{start}", f"{keyword} before the first FROM"):
            stages[-1]["instructions"].append((keyword, args.strip(), start))
    return stages


def apt_packages(stage):
    pkgs = []
    for kw, args, _ in stage["instructions"]:
        if kw == "RUN" and "apt-get install" in args:
            after = args.split("apt-get install", 1)[1].split("&&", 1)[0]
            pkgs += [t for t in shlex.split(after) if not t.startswith("-")]
    return pkgs


def needed_packages(binary):
    """Debian packages providing the binary's direct DT_NEEDED libraries."""
    out = subprocess.run(["readelf", "-d", binary], check=True, capture_output=True, text=True).stdout
    libs = re.findall(r"\(NEEDED\).*\[(.+?)\]", out)
    ldd = subprocess.run(["ldd", binary], check=True, capture_output=True, text=True).stdout
    paths = dict(re.findall(r"^\s*(\S+) => (\S+)", ldd, re.MULTILINE))
    pkgs = {}
    for lib in libs:
        p = paths.get(lib)
        if not check(p is not None and p != "not", binary, f"library {lib} not found by ldd"):
            continue
        real = os.path.realpath(p)
        res = subprocess.run(["dpkg", "-S", real], capture_output=True, text=True)
        if res.returncode != 0:  # usrmerge: dpkg may know the /lib path
            res = subprocess.run(["dpkg", "-S", real.replace("/usr/lib/", "/lib/", 1)], capture_output=True, text=True)
        if check(res.returncode == 0, binary, f"no Debian package owns {real}"):
            pkgs[lib] = res.stdout.split(":", 1)[0]
    return pkgs


# Packages every debian:12-slim image has (priority required/essential).
BASE_IMAGE_PACKAGES = {"libc6", "libstdc++6", "libgcc-s1", "zlib1g"}


def check_dockerfile(repo, binary=None):
    path = os.path.join(repo, "deploy/Dockerfile")
    stages = parse_dockerfile(path)
    if not check(len(stages) >= 2, path, "expected a build stage and a runtime stage"):
        return
    names = [s["name"] for s in stages]
    for s in stages:
        check(re.match(r"debian:12(-slim)?$", s["base"]) or s["base"] in names, f"{path}:{s['line']}",
              f"base image {s['base']} is not Debian 12")
    runtime = stages[-1]
    kws = [kw for kw, _, _ in runtime["instructions"]]
    users = [a for kw, a, _ in runtime["instructions"] if kw == "USER"]
    check(users and users[-1] not in ("root", "0"), path, "the runtime stage must end as a non-root USER")
    check("HEALTHCHECK" in kws, path, "runtime stage needs a HEALTHCHECK")
    hc = " ".join(a for kw, a, _ in runtime["instructions"] if kw == "HEALTHCHECK")
    check("/api/health" in hc, path, "HEALTHCHECK must query /api/health")
    entry = " ".join(a for kw, a, _ in runtime["instructions"] if kw == "ENTRYPOINT")
    web_dest = [shlex.split(a)[-1] for kw, a, _ in runtime["instructions"]
                if kw == "COPY" and shlex.split(a)[0] == "web-client"]
    check(web_dest and f'"--web-root", "{web_dest[0]}"' in entry, path,
          "ENTRYPOINT must pass --web-root pointing at the copied web-client/")
    envs = " ".join(a for kw, a, _ in runtime["instructions"] if kw == "ENV")
    if "0.0.0.0" in entry:
        check("--allowed-host" in entry or "SYNOPSET_ALLOWED_HOST=" in envs, path,
              "--host 0.0.0.0 needs --allowed-host (or ENV SYNOPSET_ALLOWED_HOST), else only localhost is answered")
    runtime_pkgs = apt_packages(runtime)
    for p in ("libegl-mesa0", "libgl1-mesa-dri"):
        check(p in runtime_pkgs, path, f"runtime stage must install Mesa ({p}) for CPU rendering")
    if "curl" in hc:
        check("curl" in runtime_pkgs, path, "HEALTHCHECK uses curl but the runtime does not install it")
    build_dirs = set()
    for si, s in enumerate(stages):
        for kw, args, line in s["instructions"]:
            where = f"{path}:{line}"
            if kw == "WORKDIR" and si == 0:
                build_dirs.add(args)
            if kw not in ("COPY", "ADD"):
                continue
            parts = shlex.split(args)
            flags = [p for p in parts if p.startswith("--")]
            srcs = [p for p in parts if not p.startswith("--")][:-1]
            check(srcs, where, "COPY needs a source and a destination")
            frm = [f.split("=", 1)[1] for f in flags if f.startswith("--from=")]
            if frm:
                check(frm[0] in names[:si], where, f"COPY --from={frm[0]} names no earlier stage")
                if frm[0] == stages[0]["name"]:
                    check(all(src.startswith("/build/") for src in srcs), where,
                          "artefacts copied from the build stage must come from its /build directory")
                    built = [i for kw2, a2, _ in stages[0]["instructions"] if kw2 == "RUN" for i in [a2]
                             if "-B /build" in a2 and "--target synopset" in a2]
                    check(built, where, "the build stage does not build the synopset target into /build")
                continue
            for src in srcs:
                check(os.path.exists(os.path.join(repo, src)), where, f"COPY source '{src}' does not exist in the repo")
    # The build stage must copy every directory the top-level CMakeLists.txt adds (except tests, off).
    with open(os.path.join(repo, "CMakeLists.txt"), encoding="utf-8") as f:
        subdirs = re.findall(r"^\s*add_subdirectory\((\S+?)\)", f.read(), re.MULTILINE)
    copied = [shlex.split(a)[0] for kw, a, _ in stages[0]["instructions"] if kw == "COPY"]
    for d in subdirs:
        if d == "tests":
            continue
        check(any(d == c or d.startswith(c.rstrip("/") + "/") for c in copied), path,
              f"build stage does not COPY {d} (added by CMakeLists.txt)")
    if binary:
        for lib, pkg in needed_packages(binary).items():
            check(pkg in runtime_pkgs or pkg in BASE_IMAGE_PACKAGES, path,
                  f"{os.path.basename(binary)} needs {lib} from {pkg}, which the runtime stage does not install")


# ------------------------------------------------------------------------------------- systemd
def check_systemd(repo, binary):
    unit = os.path.join(repo, "deploy/systemd/synopset.service")
    with open(unit, encoding="utf-8") as f:
        text = f.read()
    keys = {}
    for line in text.splitlines():
        m = re.match(r"^(\w+)=(.*)$", line)
        if m:
            keys.setdefault(m.group(1), []).append(m.group(2))
    check(keys.get("ProtectSystem") == ["strict"], unit, "ProtectSystem=strict is required")
    check(keys.get("Restart") == ["on-failure"], unit, "Restart=on-failure is required")
    check(keys.get("User", ["root"])[0] not in ("root", "0"), unit, "a dedicated non-root User= is required")
    ro = " ".join(keys.get("ReadOnlyPaths", []))
    exec_start = keys.get("ExecStart", [""])[0]
    argv = shlex.split(exec_start)
    # Positional arguments (dataset directories): not a flag and not a flag's value.
    data_dirs = [a for i, a in enumerate(argv[2:], 2) if not a.startswith("--") and not argv[i - 1].startswith("--")]
    check("--web-root" in exec_start, unit, "ExecStart needs --web-root (the installed web-client/)")
    check(data_dirs and all(d in ro.split() for d in data_dirs), unit,
          f"dataset paths {data_dirs} must be listed in ReadOnlyPaths=")
    with tempfile.TemporaryDirectory() as tmp:
        copy = os.path.join(tmp, "synopset-verify.service")
        with open(copy, "w", encoding="utf-8") as f:
            prog = shlex.split(exec_start)[0]
            f.write(text.replace("ExecStart=" + prog, "ExecStart=" + os.path.abspath(binary), 1))
        res = subprocess.run(["systemd-analyze", "verify", copy], capture_output=True, text=True)
        noise = [l for l in (res.stdout + res.stderr).splitlines() if "synopset-verify" in l]
        check(res.returncode == 0 and not noise, unit,
              "systemd-analyze verify failed:\n" + (res.stdout + res.stderr).strip())


def main():
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    what, repo = sys.argv[1], sys.argv[2]
    if what == "k8s":
        check_k8s(repo)
    elif what == "dockerfile":
        check_dockerfile(repo, sys.argv[3] if len(sys.argv) > 3 else None)
    elif what == "systemd":
        if not shutil.which("systemd-analyze"):
            check(False, "systemd", "systemd-analyze is not installed (scripts/setup.sh test packages)")
        else:
            check_systemd(repo, sys.argv[3])
    else:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    finish()


if __name__ == "__main__":
    main()
