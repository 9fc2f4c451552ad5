"""Design studies over many motorcycles, built on the batch of models.

* ``sensitivities``: :func:`sensitivity`, the elasticities of the modal
  frequencies (exact eigenvalue derivatives) and of ride comfort (central
  differences on a :class:`~motocontrol.ModelBatch`) to every parameter,
  with a tornado chart.

The studies sit above the ride comfort and the control layers: they
evaluate many models at once through :class:`~motocontrol.ModelBatch` and
:func:`~motocontrol.batch_comfort`.
"""

from .sensitivities import Sensitivity, sensitivity

__all__ = ["Sensitivity", "sensitivity"]
