#!/usr/bin/python3
"""The node's ROS API (topics, types, services, parameters) against test/ros/api.yaml."""
import os
import sys
import time
import unittest

import rosgraph
import rospy
import rosservice
import rostest
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))


class TestApi(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.api = yaml.safe_load(open(os.path.join(HERE, "api.yaml")))
        rospy.wait_for_service(cls.api["node"] + "/restart", timeout=30)
        time.sleep(1.0)  # let diagnostics and tf_static appear

    def test_topics_and_types(self):
        master = rosgraph.Master("/test_api")
        pubs, _, _ = master.getSystemState()
        types = dict(master.getTopicTypes())
        publishers = {t: nodes for t, nodes in pubs}
        for topic, typ in self.api["topics"].items():
            self.assertIn(topic, publishers, "nobody publishes " + topic)
            self.assertIn(self.api["node"], publishers[topic], topic + " not from the node")
            self.assertEqual(types.get(topic), typ, topic)

    def test_services_and_types(self):
        for srv, typ in self.api["services"].items():
            rospy.wait_for_service(srv, timeout=10)
            self.assertEqual(rosservice.get_service_type(srv), typ, srv)

    def test_parameters(self):
        for name, value in self.api["parameters"].items():
            self.assertEqual(rospy.get_param(name), value, name)
        # every scene key of config/paper.yaml is a private parameter of the node
        paper = yaml.safe_load(open(os.path.join(HERE, "..", "..", "config", "paper.yaml")))
        for key in paper:
            self.assertTrue(rospy.has_param(self.api["node"] + "/" + key), key)

    def test_message_fields(self):
        import importlib
        for name, fields in self.api["fields"].items():
            pkg, cls = name.split("/")
            kind = "srv" if cls.endswith(("Request", "Response")) else "msg"
            msg = getattr(importlib.import_module(pkg + "." + kind), cls)
            for f in fields:
                self.assertIn(f, msg.__slots__, "%s lost the field %s" % (name, f))


if __name__ == "__main__":
    rospy.init_node("test_api")
    rostest.rosrun("domino_sim", "test_api", TestApi, sys.argv)
