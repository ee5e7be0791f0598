"""site_dir.py PREFIX: where, relative to PREFIX, the Python running this finds packages."""
import os
import sys
import sysconfig

prefix = os.path.abspath(sys.argv[1])
version = f"python{sys.version_info[0]}.{sys.version_info[1]}"
for candidate in (os.path.join(prefix, "lib", version, "dist-packages"),
                  os.path.join(prefix, "lib", "python3", "dist-packages"),
                  os.path.join(prefix, "lib", version, "site-packages")):
    if candidate in sys.path:
        print(os.path.relpath(candidate, prefix))
        break
else:
    print(os.path.relpath(sysconfig.get_path("platlib", "posix_prefix",
                                             vars={"platbase": prefix, "base": prefix}), prefix))
