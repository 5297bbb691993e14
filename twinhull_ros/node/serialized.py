# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
Output messages kept serialized: a template whose stamp and numbers are rewritten in place.

Why: rclpy's ``publish`` of a typed message converts it field by field into C, then the
middleware serializes it. Measured on this machine in a process that has just woken from a
0.5 ms sleep (as the node does for every input), seven typed publications took about 170 µs
and seven publications of prepared bytes about 75 µs; the node publishes seven messages per
prediction (docs/ros_interface.md, bench/bench_node_latency.py). An output's layout never
changes between updates (same type, same frame id), so the node serializes one template per
output and overwrites the header stamp and the float64 fields, then publishes the bytes
(``Publisher.publish`` takes serialized messages as ``bytes``). Subscribers receive an
ordinary typed message.

No serialization rule is written here: the byte offsets are found by serializing the
template with distinct marker values through the middleware's own serializer
(``rclpy.serialization``), and every template is checked by deserializing a second filling
before it is used. A type or middleware where that check fails raises
``SerializedLayoutError``; the node then publishes typed messages as before.

Nothing here creates a node or a publisher.
"""

import struct

from rclpy.serialization import deserialize_message, serialize_message

STAMP_SECONDS_FIELD = 'header.stamp.sec'
STAMP_NANOSECONDS_FIELD = 'header.stamp.nanosec'

_FIELD_FORMATS = {'int32': 'i', 'uint32': 'I', 'double': 'd'}
"""struct codes of the field types a template may rewrite (rosidl type names)."""

_BYTE_ORDERS = ('<', '>')
"""Little- and big-endian struct prefixes; the serializer's order is found, not assumed."""

_MARKER_SECONDS = 0x2B6C_5D1E
_MARKER_NANOSECONDS = 0x3A4D_6E7F
_MARKER_DOUBLE_BASE = 1.2345678901234567e-200
"""Marker values written into the template to find each field's bytes (unlikely data)."""

_CHECK_SECONDS = 0x1122_3344
_CHECK_NANOSECONDS = 0x0566_7788
_CHECK_DOUBLE_BASE = -9.87654321e150
"""Values of the filling that checks a layout (distinct from the markers and from 0)."""


class SerializedLayoutError(ValueError):
    """The fields of a message could not be located unambiguously in its serialized form."""


def _resolve(message, path):
    """Return (the object holding the last field of dotted ``path``, that field's name)."""
    *parents, name = path.split('.')
    owner = message
    for parent in parents:
        owner = getattr(owner, parent)
    return owner, name


def _field_type(message, path):
    """Return the rosidl type name of dotted field ``path`` of ``message``."""
    try:
        owner, name = _resolve(message, path)
        return owner.get_fields_and_field_types()[name]
    except (AttributeError, KeyError):
        raise SerializedLayoutError(
            f'{type(message).__name__} has no field {path!r}') from None


def assign_fields(message, paths, values):
    """Set each dotted field of ``paths`` of ``message`` (e.g. ``'vector.x'``) to its value."""
    for path, value in zip(paths, values):
        owner, name = _resolve(message, path)
        setattr(owner, name, value)


def _fill_values(seconds, nanoseconds, double_base, count):
    """Stamp and ``count`` distinct doubles: the values of one marker or check filling."""
    return [seconds, nanoseconds] + [double_base * (index + 2) for index in range(count)]


def marker_values(count):
    """
    Return the values written to locate the fields: [seconds, nanoseconds, doubles].

    ``count`` doubles follow the stamp. A template that already holds one of them elsewhere
    is refused as ambiguous.
    """
    return _fill_values(_MARKER_SECONDS, _MARKER_NANOSECONDS, _MARKER_DOUBLE_BASE, count)


def _only_offset(data, pattern):
    """Byte offset of the single occurrence of ``pattern`` in ``data``, else None."""
    offset = data.find(pattern)
    if offset < 0 or data.find(pattern, offset + 1) >= 0:
        return None
    return offset


def _locate(data, formats, values):
    """(byte order, offsets) of the packed ``values`` in ``data``; SerializedLayoutError."""
    for order in _BYTE_ORDERS:
        offsets = [_only_offset(data, struct.pack(order + code, value))
                   for code, value in zip(formats, values)]
        if None not in offsets:
            return order, offsets
    raise SerializedLayoutError('the marker values are not each found exactly once')


def _packing_runs(order, formats, offsets):
    """
    Group the fields into runs of adjacent bytes: (byte order of the fields, runs).

    The byte order is the field indices sorted by offset, or None when that is their
    given order; each run is (struct.Struct, offset, start, stop), packing the fields
    start:stop of that order. One ``pack_into`` per run: struct pad bytes would write
    zeros over the bytes between fields (the frame id string among them).
    """
    by_offset = sorted(range(len(offsets)), key=offsets.__getitem__)
    runs, end = [], None
    for position, index in enumerate(by_offset):
        offset = offsets[index]
        if end is not None and offset < end:
            raise SerializedLayoutError('fields overlap in the serialized form')
        if offset != end:
            runs.append(['', offset, position])
        runs[-1][0] += formats[index]
        end = offset + struct.calcsize(order + formats[index])
    stops = [run[2] for run in runs[1:]] + [len(offsets)]
    runs = tuple((struct.Struct(order + codes), offset, start, stop)
                 for (codes, offset, start), stop in zip(runs, stops))
    return (None if by_offset == sorted(by_offset) else tuple(by_offset)), runs


class SerializedMessage:
    """
    A message in serialized form whose header stamp and float64 fields are rewritten.

    Parameters
    ----------
    template : ROS message with a ``header``
        Every field not named in ``value_fields`` (the frame id among them) is published as
        it is here.
    value_fields : sequence of str
        Dotted float64 fields rewritten by ``serialize`` (e.g. ``'vector.x'``), in the order
        of its ``values``.

    Raises
    ------
    SerializedLayoutError
        A field is not float64, or the fields cannot be located unambiguously, or the check
        filling does not deserialize to the values written.

    """

    __slots__ = ('message_type', 'value_fields', '_buffer', '_field_order', '_runs')

    def __init__(self, template, value_fields):
        self.message_type = type(template)
        self.value_fields = tuple(value_fields)
        paths = (STAMP_SECONDS_FIELD, STAMP_NANOSECONDS_FIELD) + self.value_fields
        formats = []
        for path in paths:
            field_type = _field_type(template, path)
            if field_type not in _FIELD_FORMATS or (
                    path in self.value_fields and field_type != 'double'):
                raise SerializedLayoutError(f'field {path!r} is {field_type}, not rewritable')
            formats.append(_FIELD_FORMATS[field_type])
        marked = deserialize_message(serialize_message(template), self.message_type)
        markers = marker_values(len(self.value_fields))
        assign_fields(marked, paths, markers)
        marked_data = serialize_message(marked)
        order, offsets = _locate(marked_data, formats, markers)
        self._field_order, self._runs = _packing_runs(order, formats, offsets)
        self._buffer = bytearray(marked_data)
        self._check(template, paths)

    def _check(self, template, paths):
        """Deserialize a check filling: every field as written, everything else as before."""
        check = _fill_values(_CHECK_SECONDS, _CHECK_NANOSECONDS, _CHECK_DOUBLE_BASE,
                             len(self.value_fields))
        seconds, nanoseconds, *values = check
        message = deserialize_message(
            self.serialize(seconds, nanoseconds, values), self.message_type)
        expected = deserialize_message(serialize_message(template), self.message_type)
        assign_fields(expected, paths, check)
        if message != expected:
            raise SerializedLayoutError(
                f'{self.message_type.__name__} does not deserialize to the values written')

    def serialize(self, stamp_seconds, stamp_nanoseconds, values):
        """
        Return the serialized message with this stamp and these values (bytes).

        ``values``: one float per ``value_fields`` entry [their units]; non-finite values
        are written as they are (the node only publishes finite predictions).
        """
        fields = (stamp_seconds, stamp_nanoseconds, *values)
        if self._field_order is not None:
            fields = [fields[index] for index in self._field_order]
        buffer = self._buffer
        for packer, offset, start, stop in self._runs:
            packer.pack_into(buffer, offset, *fields[start:stop])
        return bytes(buffer)
