"""Build hook: the top-level generated/ (the one source, written by ``make derive``) goes into the wheel as
``shimmy_sym/_generated`` so an installed package finds its evaluators anywhere.  Everything else is in
pyproject.toml."""
import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py


class BuildWithGenerated(build_py):
    """``build_py`` that also copies ``generated/`` into the package (not for editable installs, which read
    the repository's ``generated/`` directly)."""

    def run(self):
        super().run()
        if getattr(self, "editable_mode", False):
            return
        source = Path(__file__).resolve().parent / "generated"
        if not (source / "MANIFEST.json").is_file():
            raise SystemExit("generated/ is missing: run 'make derive' before building the package")
        target = Path(self.build_lib) / "shimmy_sym" / "_generated"
        shutil.rmtree(target, ignore_errors=True)
        shutil.copytree(source, target)


setup(cmdclass={"build_py": BuildWithGenerated})
