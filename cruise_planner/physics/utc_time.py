# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""Write times in seconds since the Unix epoch as ISO 8601 UTC text (messages, summaries)."""

from datetime import datetime, timezone


def format_time_utc(unix_time_s: float) -> str:
    """Return an ISO 8601 UTC time ('2017-10-18T12:00:00Z') of seconds since the Unix epoch."""
    moment = datetime.fromtimestamp(round(float(unix_time_s), 3), tz=timezone.utc)
    text = moment.strftime('%Y-%m-%dT%H:%M:%S')
    if moment.microsecond:
        text += f'.{moment.microsecond // 1000:03d}'
    return text + 'Z'
