# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# script-version: 2
"""A Catalyst script that renders nothing: the C API test runs Catalyst with it, so it
needs no display. It prints what it receives, which the test checks."""
from paraview import catalyst
from paraview.simple import TrivialProducer

options = catalyst.Options()
producer = TrivialProducer(registrationName="input")


def catalyst_execute(info):
    producer.UpdatePipeline()
    data = producer.GetDataInformation()
    steering = info.dataDescription.GetUserData()
    names = sorted(steering.GetArrayName(n) for n in range(steering.GetNumberOfArrays()))
    print("empty_pipeline: step %d points %d arrays %s steering %s" % (
        info.timestep, data.GetNumberOfPoints(),
        sorted(producer.PointData.keys()), names), flush=True)
