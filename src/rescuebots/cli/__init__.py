"""The ``rescuebots`` command line (Typer). Entry point: :func:`rescuebots.cli.main.main`."""
