# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The latest plans per channel, sent again to a client that subscribes late.

The ROS plan topics are transient local: a late subscriber gets the latest plans. Foxglove's
WebSocket channels keep nothing, so :class:`LatestMessages` keeps, per channel, the last
``depth`` messages of a forwarded topic, or the newest plan's messages of a map or fix
channel, and :class:`Resender` logs them again when a client subscribes
(``foxglove.websocket.ServerListener.on_subscribe``). foxglove-sdk 0.30.3 tells the listener
the client's id but not its sink, so the messages go to every subscriber of that channel:
the clients already subscribed see the latest plans once more (same bytes, same log time).

The listener only queues the channel's name; one thread of ours logs, so the server's own
threads never wait on our lock or on Python work.
"""

import collections
import queue
import threading
from typing import Any, Callable, Deque, Dict, List, Optional, Tuple

Logged = List[Tuple[int, bytes]]


class LatestMessages:
    """Per channel name, the messages a late subscriber is to be sent (thread-safe)."""

    def __init__(self, depth: int):
        """Keep the last depth messages of an appended channel."""
        self.depth = int(depth)
        self._lock = threading.Lock()
        self._kept: Dict[str, Deque[Tuple[int, bytes]]] = {}

    def append(self, channel: str, log_time_ns: int, data: bytes) -> None:
        """Keep one more message of a channel (the oldest beyond depth is forgotten)."""
        with self._lock:
            kept = self._kept.get(channel)
            if kept is None:
                kept = self._kept[channel] = collections.deque(maxlen=self.depth)
            kept.append((log_time_ns, data))

    def replace(self, channel: str, messages: Logged) -> None:
        """Keep exactly these messages of a channel (the newest plan's map or fixes)."""
        with self._lock:
            self._kept[channel] = collections.deque(messages)

    def of(self, channel: str) -> Logged:
        """Return the kept messages of a channel, oldest first."""
        with self._lock:
            return list(self._kept.get(channel, ()))


class Resender:
    """Logs a channel's kept messages again after a subscription, on a thread of its own."""

    def __init__(self, latest: LatestMessages, log: Callable[[str, int, bytes], None],
                 on_error: Optional[Callable[[str], None]] = None,
                 prepare: Optional[Callable[[str], None]] = None):
        """
        ``log(channel, log_time_ns, data)`` logs one message (to all its subscribers).

        ``prepare(channel)``, if given, runs first: it brings the kept messages up to date
        (the viewer makes its map layers only when a client wants them).
        """
        self._latest = latest
        self._log = log
        self._on_error = on_error
        self._prepare = prepare
        self._queue: 'queue.Queue[Optional[str]]' = queue.Queue()
        self.resent = 0
        self._thread = threading.Thread(target=self._run, name='viewer_resend', daemon=True)
        self._thread.start()

    def on_subscribe(self, client: Any, channel: Any) -> None:
        """Take a subscription (the ServerListener callback): queue its channel."""
        self._queue.put(str(channel.topic))

    def on_unsubscribe(self, client: Any, channel: Any) -> None:
        """Take an unsubscription (the ServerListener callback): nothing to do."""

    def _run(self) -> None:
        while True:
            topic = self._queue.get()
            if topic is None:
                return
            try:
                if self._prepare is not None:
                    self._prepare(topic)
                for log_time_ns, data in self._latest.of(topic):
                    self._log(topic, log_time_ns, data)
                    self.resent += 1
            except Exception as error:  # noqa: B902 - a failed resend must not end the thread
                if self._on_error is not None:
                    self._on_error(f'resending {topic}: {error!r}')

    def close(self, timeout_s: float = 5.0) -> None:
        """Stop the thread after what is queued."""
        self._queue.put(None)
        self._thread.join(timeout_s)
