"""The housing's step gate (issue 18): halving the step moves the sensor's envelope lines by at most 1 %.
Uses the envelope of ``comparisons`` (the pipeline every measured comparison uses), so it lives outside the
model tests. Runs in about 3 s (CI)."""

import dataclasses

import numpy as np
import pytest

from cases import builtin_case
from cases.housing import cwru_housing
from cases.lines import line_amplitudes
from cases.response import SENSOR
from comparisons.signals.spectra import DEFAULT_ENVELOPE_BAND_HZ, envelope_signal
from lumped import LumpedSettings, simulate


def sensor_envelope_lines(response, case):
    rate = case.simulation.sampling_rate_hz
    start = int(round(case.simulation.transient_s * rate))
    envelope = envelope_signal(response.channel_acceleration_m_s2(SENSOR)[start:], rate, DEFAULT_ENVELOPE_BAND_HZ)
    return line_amplitudes(envelope - envelope.mean(), rate, case.outer_race_frequency_hz, (1, 2, 3, 4, 5),
                           0.0).amplitudes


@pytest.mark.parametrize("name", ["two-defects-20deg", "cwru-or007-6"])
def test_step_halving_moves_the_sensor_envelope_lines_by_far_less_than_one_percent(name):
    """The CWRU housing (resonators at 2.76, 3.19 and 3.94 kHz, inside the 2-5 kHz band), 0.4 s, max_step 1e-5
    against 5e-6 s: the sensor's envelope lines f_o..5f_o move by at most 1.9e-5 (two-defects-20deg) and
    3.9e-7 (cwru-or007-6), measured; the issue asks 1 %, held at 1e-4 (5 x the larger): the housing is
    integrated exactly (ETDRK4 on its modes), only the balls' force between the stages is approximated."""
    case = builtin_case(name)
    case = dataclasses.replace(case, simulation=dataclasses.replace(case.simulation, duration_s=0.4),
                               housing=cwru_housing())
    coarse = sensor_envelope_lines(simulate(case), case)
    fine = sensor_envelope_lines(simulate(case, LumpedSettings(max_step_s=5e-6)), case)
    np.testing.assert_allclose(coarse, fine, rtol=1e-4)
