format: mllm-search.scenario/1
id: hospital-shifted-10
title: Elevators out of service; the porter and his patient wait in the Elevator Lobby
environment: hospital
schedule_type: shifted
start_time: "08:40"
time_limit_min: 45
robot_start: {region: recovery_ward}
query: >-
  Find the porter Jamal Wright, a man in a navy tunic with an ID badge and a high-visibility
  vest, and tell him the MRI department will take his patient as soon as the elevators work.
target:
  name: Jamal Wright
  appearance: {role: porter, clothing: navy tunic, accessories: [ID badge, high-visibility vest]}
  itinerary:
    - {region: patient_rooms_east, from: "08:00", to: "08:15", activity: collecting patient Otto Klein, near: bed}
    - {region: elevator_lobby, from: "08:20", to: "09:40", activity: waiting with the patient for the elevators}
    - {region: main_lobby, from: "09:45", to: "10:30", activity: patient transfers, near: wheelchair}
user_schedule:
  - "08:00-08:30 take patient Otto Klein from Patient Rooms (East) to the elevators for his MRI downstairs"
  - "08:30-09:30 supply runs to the Operating Room"
  - "09:30-11:00 patient transfers from the Main Lobby"
database:
  - "Facilities 08:18: elevators 1 and 2 out of service (power fault); the technician expects the repair by about 09:30."
  - "Radiology 08:25: Otto Klein's MRI postponed until the elevators work; porter Jamal Wright is waiting with him in the Elevator Lobby."
  - "Porter desk 08:30: porter Ali Hassan took over Jamal Wright's supply run to the Operating Room."
  - "Recovery Ward: quiet hours 13:00-14:00."
distractors:
  - name: Ali Hassan
    appearance: {role: porter, clothing: navy tunic, accessories: [ID badge]}
    itinerary:
      - {region: operating_room, from: "08:35", to: "09:30", activity: supply run, near: medical cart}
  - name: Otto Klein
    appearance: {role: patient, clothing: hospital gown, accessories: [wheelchair, wristband]}
    itinerary:
      - {region: patient_rooms_east, from: "07:00", to: "08:15", activity: waiting in bed, near: bed}
      - {region: elevator_lobby, from: "08:20", to: "09:40", activity: waiting in a wheelchair for the elevator}
  - name: Technician Paula Sousa
    appearance: {role: technician, clothing: orange overalls, accessories: [tool bag, high-visibility vest]}
    itinerary:
      - {region: elevator_lobby, from: "08:30", to: "09:35", activity: repairing the elevators}
rationale: >-
  The schedule puts Jamal Wright on supply runs to the Operating Room at 08:40, but the elevator
  fault stranded him and his patient: radiology says he is waiting in the Elevator Lobby, and the
  porter desk gave his Operating Room run to Ali Hassan, a look-alike porter without the vest.
  The robot starts at the far south end.
