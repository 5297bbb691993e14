# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
Tests of twinhull_ros.node.serialized: rewritten serialized templates (no ROS graph).

The reference is always rclpy's own typed path: a template's bytes must deserialize to the
message that setting the same fields on a typed message gives.
"""

import functools

from geometry_msgs.msg import AccelStamped, Vector3Stamped, WrenchStamped
import pytest
from rclpy.serialization import deserialize_message, serialize_message

from twinhull_ros.node.serialized import marker_values, SerializedLayoutError, SerializedMessage

WRENCH_FIELDS = ('wrench.force.y', 'wrench.torque.x', 'wrench.torque.y')
LINEAR_FIELDS = ('accel.linear.x', 'accel.linear.y', 'accel.linear.z')


def typed(message_type, frame_id, seconds, nanoseconds, fields, values):
    """Return the typed message with this frame, stamp and field values (the reference)."""
    message = message_type()
    message.header.frame_id = frame_id
    message.header.stamp.sec = seconds
    message.header.stamp.nanosec = nanoseconds
    for path, value in zip(fields, values):
        *parents, name = path.split('.')
        setattr(functools.reduce(getattr, parents, message), name, value)
    return message


# every frame id length modulo the 8-byte alignment of the doubles that follow it
@pytest.mark.parametrize('frame_id', ['', 'b', 'base_link', 'twinhull_body_frame_0123'])
@pytest.mark.parametrize('message_type, fields', [
    (Vector3Stamped, ('vector.x', 'vector.y', 'vector.z')),
    (AccelStamped, LINEAR_FIELDS),
    (WrenchStamped, WRENCH_FIELDS),
    (WrenchStamped, ('wrench.torque.y', 'wrench.force.z')),   # not in byte order
])
def test_serialized_equals_the_typed_message(frame_id, message_type, fields):
    template = message_type()
    template.header.frame_id = frame_id
    writer = SerializedMessage(template, fields)
    for seconds, nanoseconds, scale in ((0, 0, 0.0), (1797288000, 999_999_999, 1.0),
                                        (-5, 17, -3.5e7)):
        values = [scale * (index + 0.25) for index in range(len(fields))]
        data = writer.serialize(seconds, nanoseconds, values)
        assert isinstance(data, bytes)
        expected = typed(message_type, frame_id, seconds, nanoseconds, fields, values)
        assert deserialize_message(data, message_type) == expected
        # the very bytes rclpy would publish for the typed message
        assert data == serialize_message(expected)


def test_fields_not_rewritten_keep_the_template_values():
    template = AccelStamped()
    template.header.frame_id = 'lab'
    template.accel.angular.x, template.accel.angular.z = 0.5, -2.0
    writer = SerializedMessage(template, LINEAR_FIELDS)
    message = deserialize_message(writer.serialize(3, 4, [1.0, 2.0, 3.0]), AccelStamped)
    assert (message.accel.angular.x, message.accel.angular.y, message.accel.angular.z) == (
        0.5, 0.0, -2.0)
    assert message.header.frame_id == 'lab'


def test_each_result_is_its_own_copy():
    writer = SerializedMessage(Vector3Stamped(), ('vector.z',))
    first = writer.serialize(1, 0, [1.0])
    second = writer.serialize(2, 0, [2.0])
    assert deserialize_message(first, Vector3Stamped).vector.z == 1.0
    assert deserialize_message(second, Vector3Stamped).vector.z == 2.0


def test_non_double_and_unknown_fields_are_refused():
    with pytest.raises(SerializedLayoutError, match="'header.frame_id' is string"):
        SerializedMessage(Vector3Stamped(), ('header.frame_id',))
    with pytest.raises(SerializedLayoutError, match="no field 'vector.w'"):
        SerializedMessage(Vector3Stamped(), ('vector.w',))


def test_an_ambiguous_template_is_refused():
    # a template already holding the first marker value: its bytes occur twice
    stamp_and_values = marker_values(1)
    template = Vector3Stamped()
    template.vector.y = stamp_and_values[2]
    with pytest.raises(SerializedLayoutError, match='exactly once'):
        SerializedMessage(template, ('vector.x',))
