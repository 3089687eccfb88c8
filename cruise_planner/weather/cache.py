# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The weather files of one directory, loaded once and kept within a memory budget.

A request names a weather file by its id: a file name inside the configured directory.
:func:`weather_path` is the one check of an id: anything but a plain file name there (``..``,
an absolute path, a sub-folder, a link whose target is outside the directory, a hidden file)
is InvalidRequest naming ``weather_id``; :class:`WeatherCache` loads each file once per
version (its size, modification time and inode), reloads it when it changes, and evicts the
least recently used fields when the packed fields would take more than ``max_bytes``; a plan
already running keeps the field it was given. It is safe to use from many threads: a file is
read by one of them while the others asking for it wait.
"""

from dataclasses import dataclass
import os
import threading
import time
from typing import Callable, List, Optional, Tuple

from cruise_planner.physics.errors import InvalidRequest
from cruise_planner.physics.forecast_field import longitude_extent
from cruise_planner.physics.forecast_field import WeatherField

FIELD = 'weather_id'
MAX_ID_LENGTH = 255
#: Files of a weather directory that are not weather files (cfgrib's index files).
_SKIPPED_SUFFIXES = ('.idx',)


def _shown(text, limit=60):
    text = str(text)
    return repr(text) if len(text) <= limit else repr(text[:limit]) + f'... ({len(text)} chars)'


def weather_path(directory: str, weather_id: str) -> str:
    """
    Return the real path of the weather file ``weather_id`` in ``directory``.

    Raises InvalidRequest (``weather_id``) for an id that is not the plain name of a regular
    file inside the directory, links resolved.
    """
    if not directory:
        raise InvalidRequest(FIELD, 'this planner has no weather directory (parameter '
                             'weather_dir); plan without weather_id or configure one')
    if not isinstance(weather_id, str) or not weather_id:
        raise InvalidRequest(FIELD, 'must be a file name')
    if (len(weather_id) > MAX_ID_LENGTH or not weather_id.isprintable() or '/' in weather_id
            or '\\' in weather_id or weather_id.startswith('.')):
        raise InvalidRequest(FIELD, f'{_shown(weather_id)} is not a plain file name of the '
                             'weather directory (no path, no "..", no hidden file)')
    root = os.path.realpath(directory)
    target = os.path.realpath(os.path.join(root, weather_id))
    if os.path.dirname(target) != root:
        raise InvalidRequest(FIELD, f'{_shown(weather_id)} leads out of the weather directory '
                             '(a link to a file elsewhere)')
    if not os.path.isfile(target):
        known = ', '.join(weather_ids(directory)[:20]) or 'none'
        raise InvalidRequest(FIELD, f'no weather file {_shown(weather_id)} in the weather '
                             f'directory; known: {known}')
    return target


def weather_ids(directory: str) -> List[str]:
    """Return the names of the files in ``directory`` that :func:`weather_path` accepts."""
    try:
        names = sorted(os.listdir(directory))
    except OSError:
        return []
    root = os.path.realpath(directory)
    accepted = []
    for name in names:
        if name.startswith('.') or name.endswith(_SKIPPED_SUFFIXES) or not name.isprintable():
            continue
        target = os.path.realpath(os.path.join(root, name))
        if os.path.dirname(target) == root and os.path.isfile(target):
            accepted.append(name)
    return accepted


def _signature(path):
    status = os.stat(path)
    return (status.st_size, status.st_mtime_ns, status.st_ino, status.st_dev)


@dataclass(frozen=True)
class WeatherInfo:
    """What one weather file covers (``problem`` says why, when it cannot be read)."""

    weather_id: str
    file_format: str
    size_bytes: int
    readable: bool
    problem: str = ''
    south_latitude_deg: float = float('nan')
    north_latitude_deg: float = float('nan')
    west_longitude_deg: float = float('nan')
    east_longitude_deg: float = float('nan')
    global_longitude: bool = False
    pressure_levels_pa: Tuple[float, ...] = ()
    unix_times_s: Tuple[float, ...] = ()
    has_temperature: bool = False


def field_info(weather_id: str, file_format: str, size_bytes: int,
               field: WeatherField) -> WeatherInfo:
    """Return the WeatherInfo of a loaded field."""
    west, east = field.longitude_bounds_deg()
    lat = field.latitude_deg
    return WeatherInfo(
        weather_id=weather_id, file_format=file_format, size_bytes=size_bytes, readable=True,
        south_latitude_deg=float(lat[0]), north_latitude_deg=float(lat[-1]),
        west_longitude_deg=-180.0 if field.periodic else float(west),
        east_longitude_deg=180.0 if field.periodic else float(east),
        global_longitude=field.periodic,
        pressure_levels_pa=tuple(float(v) for v in field.pressure_pa),
        unix_times_s=tuple(float(v) for v in field.unix_time_s),
        has_temperature=field.has_temperature)


def file_info(path: str, weather_id: str) -> WeatherInfo:
    """Return the WeatherInfo of a file from its axes (its data are not decoded)."""
    from cruise_planner.weather.reader import read_weather_axes
    size = os.path.getsize(path)
    try:
        kind, axes, pressure_pa, times_s, has_temperature = read_weather_axes(path, weather_id)
        west, east, periodic = longitude_extent(axes['longitude_deg'], weather_id)
    except InvalidRequest as error:
        return WeatherInfo(weather_id=weather_id, file_format='', size_bytes=size,
                           readable=False, problem=error.reason)
    latitude = axes['latitude_deg']
    return WeatherInfo(
        weather_id=weather_id, file_format=kind, size_bytes=size, readable=True,
        south_latitude_deg=float(min(latitude)), north_latitude_deg=float(max(latitude)),
        west_longitude_deg=-180.0 if periodic else float(west),
        east_longitude_deg=180.0 if periodic else float(east), global_longitude=periodic,
        pressure_levels_pa=tuple(sorted(float(v) for v in pressure_pa)),
        unix_times_s=tuple(sorted(float(v) for v in times_s)), has_temperature=has_temperature)


class WeatherCache:
    """
    The weather fields of ``directory``, each loaded once per file version.

    ``max_bytes`` bounds the memory the cached fields take; a field larger than that alone
    is refused (InvalidRequest). ``reader(path, name)`` reads a file (default:
    ``reader.read_weather``); ``on_load(weather_id, field, seconds)`` is called after each
    read. ``loads`` counts the files read so far.
    """

    def __init__(self, directory: str, max_bytes: int,
                 reader: Optional[Callable[[str, str], WeatherField]] = None,
                 on_load: Optional[Callable[[str, WeatherField, float], None]] = None):
        """Remember the directory and budget; nothing is read until asked for."""
        self.directory = directory
        self.max_bytes = int(max_bytes)
        if reader is None:
            from cruise_planner.weather.reader import read_weather as reader
        # Not None: the import above binds it (mypy does not count an import as assignment).
        self._reader: Callable[[str, str], WeatherField] = reader  # type: ignore[assignment]
        self._on_load = on_load
        self._lock = threading.Lock()
        self._entries: dict = {}  # real path -> (signature, field), least recently used first
        self._loading: dict = {}  # real path -> lock held while one thread reads it
        self._infos: dict = {}    # real path -> (signature, WeatherInfo) of unloaded files
        self.loads = 0

    def path_of(self, weather_id: str) -> str:
        """Return the checked real path of an id (see :func:`weather_path`)."""
        return weather_path(self.directory, weather_id)

    @property
    def cached_bytes(self) -> int:
        """Return the memory the cached fields take, bytes."""
        with self._lock:
            return sum(entry[1].nbytes for entry in self._entries.values())

    def field(self, weather_id: str) -> WeatherField:
        """Return the field of an id: cached, or read now (once, however many ask at once)."""
        path = self.path_of(weather_id)
        signature = self._checked_signature(path, weather_id)
        found = self._cached(path, signature)
        if found is not None:
            return found
        with self._lock:
            loading = self._loading.setdefault(path, threading.Lock())
        with loading:
            signature = self._checked_signature(path, weather_id)
            found = self._cached(path, signature)
            if found is not None:
                return found
            started = time.perf_counter()
            field = self._reader(path, weather_id)
            seconds = time.perf_counter() - started
            if field.nbytes > self.max_bytes:
                raise InvalidRequest(FIELD, f'{weather_id}: the field takes '
                                     f'{field.nbytes / 2 ** 20:.0f} MiB, more than the weather '
                                     f'cache may hold ({self.max_bytes / 2 ** 20:.0f} MiB, '
                                     'parameter weather_cache_mb)')
            with self._lock:
                self.loads += 1
                self._entries.pop(path, None)
                self._entries[path] = (signature, field)
                self._infos.pop(path, None)
                self._evict(keep=path)
            if self._on_load is not None:
                self._on_load(weather_id, field, seconds)
            return field

    @staticmethod
    def _checked_signature(path, weather_id):
        try:
            return _signature(path)
        except OSError as error:
            raise InvalidRequest(FIELD, f'{weather_id}: cannot be read: '
                                 f'{error.strerror or error}') from None

    def _cached(self, path, signature):
        with self._lock:
            entry = self._entries.get(path)
            if entry is None or entry[0] != signature:
                return None
            self._entries[path] = self._entries.pop(path)    # most recently used last
            return entry[1]

    def _evict(self, keep):
        total = sum(entry[1].nbytes for entry in self._entries.values())
        for path in list(self._entries):
            if total <= self.max_bytes:
                break
            if path != keep:
                total -= self._entries.pop(path)[1].nbytes

    def infos(self) -> List[WeatherInfo]:
        """Return what each weather file of the directory covers (unreadable ones say why)."""
        from cruise_planner.weather.reader import file_format
        result = []
        for weather_id in weather_ids(self.directory):
            path = os.path.realpath(os.path.join(self.directory, weather_id))
            try:
                signature = _signature(path)
                file_format(path, weather_id)     # skips files that are not GRIB or NetCDF
            except (OSError, InvalidRequest):
                continue            # gone meanwhile, or not a weather file at all
            with self._lock:
                entry = self._entries.get(path)
                known = self._infos.get(path)
            if entry is not None and entry[0] == signature:
                info = field_info(weather_id, file_format(path, weather_id), signature[0],
                                  entry[1])
            elif known is not None and known[0] == signature:
                info = known[1]
            else:
                info = file_info(path, weather_id)
                with self._lock:
                    self._infos[path] = (signature, info)
            result.append(info if info.weather_id == weather_id else
                          WeatherInfo(**{**info.__dict__, 'weather_id': weather_id}))
        return result
