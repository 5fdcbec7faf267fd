format: mllm-search.scenario/1
id: hospital-complete-10
title: The volunteer at the information desk in the Main Lobby
environment: hospital
schedule_type: complete
start_time: "14:50"
time_limit_min: 45
robot_start: {region: operating_room}
query: >-
  Find the volunteer Martin Ruiz, a man in a green vest with a name tag and a grey beanie, and
  give him the updated visitor map for the information desk.
target:
  name: Martin Ruiz
  appearance: {role: volunteer, clothing: green vest, accessories: [name tag, grey beanie]}
  itinerary:
    - {region: main_lobby, from: "14:00", to: "17:00", activity: information desk at the nurses' station, near: reception desk}
user_schedule:
  - "14:00-17:00 information desk at the nurses' station in the Main Lobby"
  - "17:00-17:15 hand the desk over to the evening volunteer"
database:
  - "Volunteer rota today: Martin Ruiz, information desk in the Main Lobby 14:00-17:00; Ana Lima, wheelchair escort service 13:00-16:00."
  - "Main Lobby: the west vending machine is out of order."
  - "Operating Room: no surgeries after 14:00 today."
distractors:
  - name: Ana Lima
    appearance: {role: volunteer, clothing: green vest, accessories: [name tag]}
    itinerary:
      - {region: elevator_lobby, from: "14:30", to: "15:10", activity: escorting a visitor to the elevator}
      - {region: main_lobby, from: "15:15", to: "16:00", activity: wheelchair escort service, near: wheelchair}
  - name: Mr. Jonas Weller
    appearance: {role: visitor, clothing: green jacket, accessories: [grey beanie]}
    itinerary:
      - {region: main_lobby, from: "14:20", to: "15:40", activity: waiting, near: chair}
  - name: Cleaner Joy Mwangi
    appearance: {role: cleaner, clothing: lilac uniform, accessories: [yellow gloves]}
    itinerary:
      - {region: operating_room, from: "14:15", to: "15:30", activity: cleaning the theatre, near: medical cart}
rationale: >-
  The complete schedule and the volunteer rota put Martin Ruiz at the information desk in the
  Main Lobby all afternoon; the robot starts far away in the Operating Room. Ana Lima is a
  look-alike volunteer without the beanie; Jonas Weller wears a green jacket and a grey beanie.
