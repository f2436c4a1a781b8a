"""Training, export and evaluation of the safety module's person-near classifier.

Imports no rospy: everything here runs and is tested without a roscore.
"""
