"""The thesis's studies, reproduced through the packaged FMUs (fmpy).

One module per chapter or group: `ch3_string` (the isolated axially moving
string), `ch3_coupled` (one span coupled with its rolls), `ch4` (two spans),
`ch5` (the uflex machine and the frequency map), `ch6` (boundary control),
`lines` (the real lines: dancers; their machines in `line_machines`),
`traction` (pull_roll: the traction map, a slip episode).
Shared: `fmu` (running an FMU), `common` (theory, spectra, CSV, figures),
`sweep` (Dask), `registry` (studies by id), `gallery` (docs/studies/README.md).
Run them with `scripts/studies.sh [ids...]` or `python -m studies`.
"""

from .registry import STUDIES
from . import ch3_string, ch3_coupled, ch4, ch5, ch6, lines, traction  # noqa: F401, E401  (each module registers its studies)

ALL = list(STUDIES)
