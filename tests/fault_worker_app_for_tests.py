"""``celery -A tests.fault_worker_app_for_tests worker``: the product worker plus both test kinds
(``sleep_test`` and the fanned-out ``test_sum_squares``), for the worker-fault tests."""

from tests import fanout_kind_for_tests, jobkinds_for_tests  # noqa: F401  (register the test kinds)
from hullab_worker.celery_app import app  # noqa: E402,F401
