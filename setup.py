"""Builds the Python module with CMake: the compiled stn._stn (target stn_python) beside the
package apps/python/stn. STN_BUILD_DIR: a CMake build of this tree to reuse (else build-python/,
configured here for the Python that runs this)."""

import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent
SCRATCH = ROOT / "build-python"
SCRATCH.mkdir(exist_ok=True)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = pathlib.Path(os.environ.get("STN_BUILD_DIR") or SCRATCH / "cmake")
        if not (build / "CMakeCache.txt").exists():
            subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                            f"-DPython3_EXECUTABLE={sys.executable}", "-DBUILD_TESTING=OFF"],
                           check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "stn_python", "-j",
                        str(os.cpu_count() or 1)], check=True)
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(build / "python" / "stn" / target.name, target)


setup(
    packages=["stn"],
    package_dir={"": "apps/python"},
    package_data={"stn": ["__init__.pyi", "py.typed"]},
    ext_modules=[Extension("stn._stn", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": str(SCRATCH / "setuptools")},
             "egg_info": {"egg_base": str(SCRATCH)}},
)
