"""Builds the `multigoal` extension module with the project's CMake for `pip install .`.

The module is CMake's target multigoal_python, built in MULTIGOAL_CMAKE_BUILD_DIR when that
names an existing build tree (the tests reuse theirs), else in build/pip/ (Release, without the
tests and benchmarks). The data directory and the viewer script go to PREFIX/share/multigoal,
where the installed module looks for them (core/src/data_paths.cpp).
"""
import os
import pathlib
import re
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


def version():
    text = (ROOT / "CMakeLists.txt").read_text()
    match = re.search(r"project\(multigoal VERSION ([0-9.]+)", text)
    if not match:
        raise RuntimeError("CMakeLists.txt: no 'project(multigoal VERSION x.y.z' line")
    return match.group(1)


def build_dir():
    given = os.environ.get("MULTIGOAL_CMAKE_BUILD_DIR", "")
    return pathlib.Path(given).resolve() if given else ROOT / "build" / "pip"


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        tree = build_dir()
        # A tree given is built as it is configured; build/pip is (re)configured every time,
        # which costs little once it is.
        if not os.environ.get("MULTIGOAL_CMAKE_BUILD_DIR") or not (tree / "CMakeCache.txt").exists():
            # Argument lists, never a shell: no path becomes code.
            subprocess.run(
                ["cmake", "-S", str(ROOT), "-B", str(tree), "-DCMAKE_BUILD_TYPE=Release",
                 "-DMULTIGOAL_BUILD_TESTS=OFF", "-DMULTIGOAL_BUILD_BENCHMARKS=OFF",
                 "-DPython3_EXECUTABLE=" + sys.executable],
                check=True)
        jobs = str(os.cpu_count() or 2)
        targets = ["multigoal_python"]
        cache = (tree / "CMakeCache.txt").read_text()
        if re.search(r"^MULTIGOAL_VIEWER:BOOL=ON$", cache, re.M):
            targets.append("multigoal_viewer_js")
        subprocess.run(["cmake", "--build", str(tree), "-j", jobs, "--target", *targets],
                       check=True)
        suffix = sysconfig.get_config_var("EXT_SUFFIX")
        built = tree / "python" / ("multigoal" + suffix)
        if not built.exists():
            found = ", ".join(p.name for p in (tree / "python").glob("multigoal*.so")) or "none"
            raise RuntimeError(f"{tree / 'python'}: no multigoal{suffix} for this Python "
                               f"({sys.version.split()[0]}); found: {found}")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        self.copy_file(str(built), str(target))


def data_files():
    """(directory under the prefix, [files]) for every file of data/ and the viewer script."""
    out = []
    data = ROOT / "data"
    for folder in sorted({p.parent for p in data.rglob("*") if p.is_file()}):
        files = sorted(str(p.relative_to(ROOT)) for p in folder.iterdir() if p.is_file())
        out.append((str(pathlib.Path("share/multigoal") / folder.relative_to(data)), files))
    # Built by build_ext before install_data copies it; not when a tree given has it off.
    cache = build_dir() / "CMakeCache.txt"
    if not cache.exists() or not re.search(r"^MULTIGOAL_VIEWER:BOOL=OFF$", cache.read_text(), re.M):
        out.append(("share/multigoal/view", [str(build_dir() / "view" / "viewer.js")]))
    return out


setup(
    version=version(),
    ext_modules=[Extension("multigoal", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    data_files=data_files(),
)
