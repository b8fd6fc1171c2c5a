"""The ``patrol-sumo`` command line: parsing and output only."""
