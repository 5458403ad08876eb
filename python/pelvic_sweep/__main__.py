"""`python -m pelvic_sweep --help`."""

from .driver import main

raise SystemExit(main())
