# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""A headless stand-in for the ParaView GUI's Catalyst > Connect (pvpython): listens for
Catalyst Live on a port, accepts the simulation's connection and reports the channels the
simulation publishes, as the GUI's Pipeline Browser shows them under "catalyst:". The same
calls as pqLiveInsituVisualizationManager makes, without Qt.

usage: pvpython live_listener.py PORT SECONDS
Prints "live: listening on PORT", then "live: channels [...]" whenever they change, and
"live: done" after SECONDS.
"""
import sys
import time

from paraview import servermanager, simple  # noqa: F401  (simple connects to the builtin session)
from paraview.modules.vtkRemotingCore import vtkProcessModule
from paraview.modules.vtkRemotingServerManager import vtkSMProxyManager, vtkSMSession


def main():
    port, seconds = int(sys.argv[1]), float(sys.argv[2])
    display = servermanager.ActiveConnection.Session
    link = display.GetSessionProxyManager().NewProxy("coprocessing", "LiveInsituLink")
    link.GetProperty("InsituPort").SetElement(0, port)
    link.GetProperty("ProcessType").SetElement(0, 0)  # vtkLiveInsituLink::LIVE: this side
    link.UpdateVTKObjects()
    # The "catalyst:" session that mirrors the simulation's pipeline.
    module = vtkProcessModule.GetProcessModule()
    catalyst = module.GetSession(vtkSMSession.ConnectToCatalyst())
    link.SetInsituProxyManager(catalyst.GetSessionProxyManager())
    link.InvokeCommand("Initialize")
    vtkSMProxyManager.GetProxyManager().SetActiveSession(display)
    print("live: listening on", port, flush=True)
    network = module.GetNetworkAccessManager()
    start, last = time.time(), None
    while time.time() - start < seconds:
        network.ProcessEvents(100)
        proxies = catalyst.GetSessionProxyManager()
        channels = [proxies.GetProxyName("sources", n)
                    for n in range(proxies.GetNumberOfProxies("sources"))]
        if channels != last:
            print("live: channels", channels, flush=True)
            last = channels
    print("live: done", flush=True)


if __name__ == "__main__":
    main()
