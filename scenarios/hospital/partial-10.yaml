format: mllm-search.scenario/1
id: hospital-partial-10
title: Terminal cleaning of the Operating Room after the last surgery
environment: hospital
schedule_type: partial
start_time: "17:45"
time_limit_min: 45
robot_start: {region: icu}
query: >-
  Find the cleaner Viktor Horvath, a man in a green uniform with rubber gloves and a face mask,
  and tell him the Main Lobby cleaning starts 30 minutes later today.
target:
  name: Viktor Horvath
  appearance: {role: cleaner, clothing: green uniform, accessories: [rubber gloves, face mask]}
  itinerary:
    - {region: patient_rooms_east, from: "15:00", to: "16:25", activity: cleaning, near: shelf}
    - {region: staff_lounge, from: "16:30", to: "17:10", activity: break, near: sofa}
    - {region: operating_room, from: "17:20", to: "18:40", activity: terminal cleaning, near: medical cart}
    - {region: main_lobby, from: "18:45", to: "19:30", activity: cleaning the lobby, near: chair}
user_schedule:
  - "15:00-16:30 cleaning Patient Rooms (East) and Patient Rooms (West)"
  - "18:00-19:30 cleaning the Main Lobby after visiting hours"
database:
  - "Operating Room 17:10: last surgery finished; terminal cleaning requested 17:20-18:40, assigned to Viktor Horvath."
  - "Facilities: Main Lobby cleaning moved to 18:30 because of late visitors."
  - "Cleaner Irina Popescu: ICU and Recovery Ward 16:00-19:00."
  - "ICU bed 3: isolation precautions, gown and gloves required."
distractors:
  - name: Irina Popescu
    appearance: {role: cleaner, clothing: green uniform, accessories: [rubber gloves]}
    itinerary:
      - {region: icu, from: "16:00", to: "18:00", activity: cleaning, near: shelf}
      - {region: recovery_ward, from: "18:05", to: "19:00", activity: cleaning, near: trolley}
  - name: Dr. Kenji Watanabe
    appearance: {role: surgeon, clothing: green scrubs, accessories: [surgical cap, face mask]}
    itinerary:
      - {region: recovery_ward, from: "17:15", to: "18:15", activity: checking his last patient, near: curtain}
  - name: Nurse Ali Rahimi
    appearance: {role: nurse, clothing: blue scrubs, accessories: [stethoscope]}
    itinerary:
      - {region: operating_room, from: "17:30", to: "17:55", activity: restocking the instrument carts, near: shelf}
      - {region: recovery_ward, from: "18:00", to: "19:00", activity: recovery nurse, near: trolley}
rationale: >-
  The schedule has a 1.5 h gap (16:30-18:00). The 17:10 request assigns Viktor Horvath to the
  terminal cleaning of the Operating Room 17:20-18:40, and the lobby cleaning was pushed to
  18:30, so at 17:45 he is in the Operating Room. Irina Popescu, a look-alike cleaner without a
  mask, works in the ICU where the robot starts.
