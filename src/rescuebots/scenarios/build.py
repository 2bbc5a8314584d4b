"""Write the shipped scenario files afresh: ``python -m rescuebots.scenarios.build``.

For the project's developers: it regenerates ``data/`` from the recorded seeds. A test checks that
the files on disk equal what this writes.
"""

from __future__ import annotations

import shutil

import yaml

from rescuebots.model.io import save_scenario
from rescuebots.scenarios.library import DATA, SUITES, build_suite


def main() -> None:
    """Regenerate every shipped suite."""
    DATA.mkdir(parents=True, exist_ok=True)
    save_scenario(build_suite("cart")[0], DATA / "cart.yaml")
    for name, (seed, count, cfg) in SUITES.items():
        folder = DATA / name
        shutil.rmtree(folder, ignore_errors=True)
        folder.mkdir()
        (folder / "suite.yaml").write_text(
            yaml.safe_dump({"name": name, "seed": seed, "count": count, "generator": cfg.to_dict()}, sort_keys=False)
        )
        for s in build_suite(name):
            save_scenario(s, folder / f"{s.name}.yaml")
        print(f"{name}: {count} scenarios in {folder}")


if __name__ == "__main__":
    main()
